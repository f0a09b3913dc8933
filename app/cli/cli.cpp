#include "app/cli/cli.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace asl::cli {

Arguments::Arguments(std::string command, std::vector<std::string> args)
    : command_(std::move(command)), given_(args) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      Fail("unexpected argument '" + arg + "' (flags look like --name value)");
    }
    Flag flag;
    const size_t equals = arg.find('=');
    if (equals != std::string::npos) {
      flag.name = arg.substr(0, equals);
      flag.value = arg.substr(equals + 1);
    } else {
      flag.name = arg;
      if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) flag.value = args[++i];
    }
    for (const Flag& other : flags_) {
      if (other.name == flag.name) Fail(flag.name + " is given twice");
    }
    flags_.push_back(std::move(flag));
  }
}

void Arguments::Fail(const std::string& message) const {
  throw InputError("asl " + command_ + ": " + message);
}

Arguments::Flag* Arguments::Find(const std::string& flag) {
  known_.push_back(flag);
  for (Flag& f : flags_) {
    if (f.name == flag) {
      f.used = true;
      return &f;
    }
  }
  return nullptr;
}

std::string Arguments::String(const std::string& flag, const std::string& what_it_is) {
  Flag* f = Find(flag);
  if (f == nullptr) Fail(flag + " is required (" + what_it_is + ")");
  if (!f->value || f->value->empty()) Fail(flag + " needs a value (" + what_it_is + ")");
  return *f->value;
}

std::string Arguments::String(const std::string& flag, const std::string& default_value,
                              const std::string& what_it_is) {
  Flag* f = Find(flag);
  if (f == nullptr) return default_value;
  if (!f->value || f->value->empty()) Fail(flag + " needs a value (" + what_it_is + ")");
  return *f->value;
}

std::optional<std::string> Arguments::Optional(const std::string& flag) {
  Flag* f = Find(flag);
  if (f == nullptr) return std::nullopt;
  if (!f->value || f->value->empty()) Fail(flag + " needs a value");
  return f->value;
}

double Arguments::Number(const std::string& flag, double default_value) {
  const std::optional<std::string> text = Optional(flag);
  if (!text) return default_value;
  size_t consumed = 0;
  double value = 0.0;
  try {
    value = std::stod(*text, &consumed);
  } catch (const std::exception&) {
    consumed = 0;
  }
  if (consumed != text->size() || !std::isfinite(value)) {
    Fail(flag + " must be a number, got '" + *text + "'");
  }
  return value;
}

long long Arguments::Integer(const std::string& flag, long long default_value) {
  const std::optional<std::string> text = Optional(flag);
  if (!text) return default_value;
  size_t consumed = 0;
  long long value = 0;
  try {
    value = std::stoll(*text, &consumed);
  } catch (const std::exception&) {
    consumed = 0;
  }
  if (consumed != text->size()) Fail(flag + " must be a whole number, got '" + *text + "'");
  return value;
}

std::string Arguments::Choice(const std::string& flag, const std::vector<std::string>& choices,
                              const std::string& default_value) {
  const std::optional<std::string> text = Optional(flag);
  if (!text) return default_value;
  for (const std::string& choice : choices) {
    if (*text == choice) return choice;
  }
  std::string list;
  for (size_t i = 0; i < choices.size(); ++i) list += (i ? "|" : "") + choices[i];
  Fail(flag + " must be one of " + list + ", got '" + *text + "'");
}

bool Arguments::Switch(const std::string& flag) {
  Flag* f = Find(flag);
  if (f == nullptr) return false;
  if (f->value) Fail(flag + " takes no value, got '" + *f->value + "'");
  return true;
}

std::vector<double> Arguments::Numbers(const std::string& flag, int count) {
  const std::string text = String(flag, std::to_string(count) + " comma-separated numbers");
  std::vector<double> numbers;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    size_t consumed = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &consumed);
    } catch (const std::exception&) {
      consumed = 0;
    }
    if (consumed != item.size() || !std::isfinite(value)) {
      Fail(flag + " must be " + std::to_string(count) + " comma-separated numbers, got '" + text +
           "'");
    }
    numbers.push_back(value);
  }
  if (static_cast<int>(numbers.size()) != count) {
    Fail(flag + " must be " + std::to_string(count) + " comma-separated numbers, got '" + text +
         "'");
  }
  return numbers;
}

void Arguments::Finish() const {
  for (const Flag& f : flags_) {
    if (f.used) continue;
    std::string list;
    for (size_t i = 0; i < known_.size(); ++i) list += (i ? ", " : "") + known_[i];
    Fail("unknown flag " + f.name + " (this command takes: " + list + ")");
  }
}

namespace {
std::vector<Command>& Registry() {
  static std::vector<Command> commands;
  return commands;
}
}  // namespace

bool RegisterCommand(Command command) {
  Registry().push_back(std::move(command));
  return true;
}

const std::vector<Command>& Commands() { return Registry(); }

void PrintJson(const nlohmann::json& object) { std::cout << object.dump() << std::endl; }

ProgressBar::ProgressBar(std::string label, double total)
    : label_(std::move(label)),
      total_(total > 0.0 ? total : 1.0),
      enabled_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

void ProgressBar::Update(double done, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  const double fraction = std::clamp(done / total_, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::fprintf(stderr, "\r%s [%s%s] %5.1f%%  %s  ETA %dm%02ds   ", label_.c_str(),
               std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
               100.0 * fraction, detail.c_str(), static_cast<int>(eta) / 60,
               static_cast<int>(eta) % 60);
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (!enabled_) return;
  std::fprintf(stderr, "\n");
}

}  // namespace asl::cli
