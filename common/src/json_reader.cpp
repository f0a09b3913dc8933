#include "common/json_reader.h"

#include <climits>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace asl {
namespace {

std::string TypeName(const nlohmann::json& value) {
  if (value.is_number_integer() || value.is_number_unsigned()) return "an integer";
  if (value.is_number_float()) return "a number";
  return std::string("a ") + value.type_name();
}

std::string Join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

}  // namespace

JsonValue::JsonValue(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

void JsonValue::Fail(std::string_view message) const {
  throw InputError(source_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " +
                   std::string(message));
}

double JsonValue::AsNumber() const {
  if (!value_->is_number()) Fail("must be a number, got " + TypeName(*value_));
  const double number = value_->get<double>();
  if (!std::isfinite(number)) Fail("must be finite");
  return number;
}

long long JsonValue::AsInteger() const {
  if (!value_->is_number_integer() && !value_->is_number_unsigned()) {
    Fail("must be an integer, got " + TypeName(*value_));
  }
  if (value_->is_number_unsigned() &&
      value_->get<unsigned long long>() > static_cast<unsigned long long>(LLONG_MAX)) {
    Fail("integer too large");
  }
  return value_->get<long long>();
}

bool JsonValue::AsBool() const {
  if (!value_->is_boolean()) Fail("must be true or false, got " + TypeName(*value_));
  return value_->get<bool>();
}

std::string JsonValue::AsString() const {
  if (!value_->is_string()) Fail("must be a string, got " + TypeName(*value_));
  return value_->get<std::string>();
}

JsonObject JsonValue::AsObject() const { return JsonObject(*value_, source_, path_); }

JsonArray JsonValue::AsArray() const { return JsonArray(*value_, source_, path_); }

std::vector<double> JsonValue::AsNumbers(int count) const {
  if (!value_->is_array()) {
    Fail(count >= 0
             ? "must be an array of " + std::to_string(count) + " numbers, got " + TypeName(*value_)
             : "must be an array of numbers, got " + TypeName(*value_));
  }
  if (count >= 0 && value_->size() != static_cast<size_t>(count)) {
    Fail("must have exactly " + std::to_string(count) + " numbers, got " +
         std::to_string(value_->size()));
  }
  const JsonArray array = AsArray();
  std::vector<double> numbers;
  numbers.reserve(array.size());
  for (size_t i = 0; i < array.size(); ++i) numbers.push_back(array[i].AsNumber());
  return numbers;
}

JsonObject::JsonObject(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {
  if (!value.is_object()) {
    throw InputError(source_ + ": " + (path_.empty() ? std::string("(top level)") : path_) +
                     ": must be an object {...}, got " + TypeName(value));
  }
}

std::string JsonObject::PathOf(std::string_view key) const { return Join(path_, key); }

void JsonObject::Fail(std::string_view key, std::string_view message) const {
  throw InputError(source_ + ": " + PathOf(key) + ": " + std::string(message));
}

bool JsonObject::Has(std::string_view key) const {
  return value_->find(std::string(key)) != value_->end();
}

JsonValue JsonObject::Get(std::string_view key) {
  const auto it = value_->find(std::string(key));
  if (it == value_->end()) Fail(key, "missing required key");
  used_.insert(std::string(key));
  return JsonValue(*it, source_, PathOf(key));
}

double JsonObject::Number(std::string_view key) { return Get(key).AsNumber(); }

double JsonObject::Number(std::string_view key, double default_value) {
  return Has(key) ? Get(key).AsNumber() : default_value;
}

long long JsonObject::Integer(std::string_view key) { return Get(key).AsInteger(); }

long long JsonObject::Integer(std::string_view key, long long default_value) {
  return Has(key) ? Get(key).AsInteger() : default_value;
}

bool JsonObject::Bool(std::string_view key, bool default_value) {
  return Has(key) ? Get(key).AsBool() : default_value;
}

std::string JsonObject::String(std::string_view key) { return Get(key).AsString(); }

std::string JsonObject::String(std::string_view key, const std::string& default_value) {
  return Has(key) ? Get(key).AsString() : default_value;
}

std::vector<double> JsonObject::Numbers(std::string_view key, int count) {
  return Get(key).AsNumbers(count);
}

JsonObject JsonObject::Object(std::string_view key) { return Get(key).AsObject(); }

JsonArray JsonObject::Array(std::string_view key) { return Get(key).AsArray(); }

void JsonObject::Finish(const std::vector<std::string>& known_keys) const {
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (used_.count(it.key()) != 0) continue;
    std::ostringstream message;
    message << "unknown key";
    std::vector<std::string> known = known_keys;
    if (known.empty()) known.assign(used_.begin(), used_.end());
    if (!known.empty()) {
      message << " (known keys here: ";
      for (size_t i = 0; i < known.size(); ++i) message << (i ? ", " : "") << known[i];
      message << ")";
    }
    throw InputError(source_ + ": " + PathOf(it.key()) + ": " + message.str());
  }
}

JsonArray::JsonArray(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {
  if (!value.is_array()) {
    throw InputError(source_ + ": " + path_ + ": must be an array [...], got " + TypeName(value));
  }
}

JsonValue JsonArray::operator[](size_t index) const {
  return JsonValue((*value_)[index], source_, path_ + "[" + std::to_string(index) + "]");
}

nlohmann::json ParseJsonText(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& error) {
    // nlohmann reports a byte offset; turn it into line and column for the user
    size_t line = 1, column = 1;
    const size_t limit = std::min(error.byte > 0 ? error.byte - 1 : 0, text.size());
    for (size_t i = 0; i < limit; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = error.what();
    const size_t colon = what.find("parse error");
    if (colon != std::string::npos) what = what.substr(colon);
    throw InputError(source + ": line " + std::to_string(line) + ", column " +
                     std::to_string(column) + ": invalid JSON: " + what);
  } catch (const nlohmann::json::out_of_range& error) {
    // e.g. "number overflow parsing '2e888888'" (a number beyond the range of a double)
    throw InputError(source + ": invalid JSON: " + error.what() +
                     " (write numbers within the range of a double)");
  }
}

}  // namespace asl
