// asl-figures: draws the figures of docs/RESULTS.md from run folders, with the app's own
// PlotWidget (the same plots the desktop app shows), offscreen.
//
//   asl-figures curves --out F.png [--csv F.csv] [--title T] [--y return|avg_reward|collision|
//               length|mean_v] [--x env_steps|episode] [--window N] [--size WxH] [--level L]
//               RUN[=LABEL] ...
//   asl-figures velocities --out F.png [--csv F.csv] [--title T] [--size WxH] EXPLORE_DIR
#include <QApplication>
#include <QColor>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "app/figures/run_curves.h"
#include "app/gui/plots/plot_widget.h"
#include "common/error.h"

namespace {

using asl::InputError;
using asl::figures::Curve;

constexpr const char* kUsage =
    "usage:\n"
    "  asl-figures curves --out F.png [--csv F.csv] [--title T] [--y QUANTITY] [--x AXIS]\n"
    "              [--window N] [--size WxH] [--level L] [--max-x X] RUN[=LABEL] ...\n"
    "      QUANTITY: return (default), avg_reward, collision, length, mean_v\n"
    "      AXIS: env_steps (default), episode; --window: moving average over N episodes\n"
    "      (default 100); --level L prints, per run, the first x where the curve reaches L;\n"
    "      --max-x X draws only x <= X (e.g. the common budget of runs of different length)\n"
    "  asl-figures velocities --out F.png [--csv F.csv] [--title T] [--size WxH] EXPLORE_DIR\n"
    "      v and omega over time from an `asl explore` folder (velocities.csv)\n";

// Colour-blind-safe line colours (Okabe-Ito), in the order runs are given.
const std::vector<QColor> kColors = {QColor(0, 114, 178), QColor(213, 94, 0),
                                     QColor(0, 158, 115), QColor(204, 121, 167),
                                     QColor(230, 159, 0), QColor(86, 180, 233)};

struct Flags {
  std::map<std::string, std::string> values;  // --name value
  std::vector<std::string> positional;
};

Flags ParseFlags(int argc, char** argv, int first, const std::vector<std::string>& known) {
  Flags flags;
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      flags.positional.push_back(arg);
      continue;
    }
    const std::string name = arg.substr(2);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw InputError(arg + ": unknown flag (see asl-figures --help)");
    }
    if (i + 1 >= argc) throw InputError(arg + ": needs a value");
    flags.values[name] = argv[++i];
  }
  if (flags.values.count("out") == 0) throw InputError("--out F.png is required");
  return flags;
}

std::string Get(const Flags& f, const std::string& name, const std::string& fallback) {
  const auto it = f.values.find(name);
  return it == f.values.end() ? fallback : it->second;
}

int ParseInt(const std::string& flag, const std::string& text, int min_value) {
  size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < min_value) {
    throw InputError("--" + flag + " " + text +
                     ": expected an integer >= " + std::to_string(min_value));
  }
  return value;
}

QSize ParseSize(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) throw InputError("--size " + text + ": expected WxH, e.g. 900x420");
  return {ParseInt("size", text.substr(0, x), 200), ParseInt("size", text.substr(x + 1), 120)};
}

void Write(asl::app::PlotWidget& plot, const Flags& flags) {
  plot.resize(ParseSize(Get(flags, "size", "900x420")));
  plot.ExportPng(QString::fromStdString(flags.values.at("out")));
  if (flags.values.count("csv") != 0)
    plot.ExportCsv(QString::fromStdString(flags.values.at("csv")));
}

QString QuantityLabel(const std::string& y) {
  if (y == "avg_reward") return "average instantaneous reward";
  if (y == "collision") return "collision rate";
  if (y == "length") return "episode length (steps)";
  if (y == "mean_v") return "mean speed (m/s)";
  return "episode return";
}

int Curves(const Flags& flags) {
  if (flags.positional.empty()) throw InputError("curves: give at least one RUN folder");
  const std::string y = Get(flags, "y", "return");
  const std::string x = Get(flags, "x", "env_steps");
  const auto quantity = asl::figures::ParseEpisodeQuantity(y);
  const auto axis = asl::figures::ParseEpisodeAxis(x);
  const int window = ParseInt("window", Get(flags, "window", "100"), 1);
  const double max_x = flags.values.count("max-x") != 0 ? std::stod(flags.values.at("max-x"))
                                                        : std::numeric_limits<double>::infinity();
  const QString y_label = QuantityLabel(y) + QString(" (mean of %1 episodes)").arg(window);
  asl::app::PlotWidget plot(QString::fromStdString(Get(flags, "title", "")),
                            x == "episode" ? "episode" : "environment steps", y_label);
  for (size_t r = 0; r < flags.positional.size(); ++r) {
    const std::string& spec = flags.positional[r];
    const size_t eq = spec.find('=');
    const std::string dir = spec.substr(0, eq);
    const std::string label = eq == std::string::npos ? dir : spec.substr(eq + 1);
    const Curve curve = asl::figures::EpisodeCurve(asl::figures::ReadCsv(dir + "/episodes.csv"),
                                                   quantity, axis, window);
    const int series = plot.AddSeries(QString::fromStdString(label), kColors[r % kColors.size()]);
    for (size_t i = 0; i < curve.x.size() && curve.x[i] <= max_x; ++i) {
      plot.Append(series, curve.x[i], curve.y[i]);
    }
    if (flags.values.count("level") != 0) {
      const double level = std::stod(flags.values.at("level"));
      const double reach = asl::figures::FirstReach(curve, level);
      std::cout << label << ": " << (reach < 0 ? "never reaches " : "reaches ") << level;
      if (reach >= 0) std::cout << " at " << x << " " << reach;
      std::cout << " (last " << (curve.y.empty() ? 0.0 : curve.y.back()) << ")\n";
    }
  }
  Write(plot, flags);
  return 0;
}

int Velocities(const Flags& flags) {
  if (flags.positional.size() != 1) throw InputError("velocities: give one asl explore folder");
  const asl::figures::CsvTable table =
      asl::figures::ReadCsv(flags.positional[0] + "/velocities.csv");
  const std::vector<double> t = table.Column("time_s");
  const std::vector<double> v = table.Column("v_mps");
  const std::vector<double> w = table.Column("omega_radps");
  asl::app::PlotWidget plot(QString::fromStdString(Get(flags, "title", "")), "time (s)",
                            "v (m/s), ω (rad/s)");
  const int sv = plot.AddSeries("linear v (m/s)", kColors[0]);
  const int sw = plot.AddSeries("angular ω (rad/s)", kColors[1]);
  for (size_t i = 0; i < t.size(); ++i) {
    plot.Append(sv, t[i], v[i]);
    plot.Append(sw, t[i], w[i]);
  }
  Write(plot, flags);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  // figures are drawn offscreen: no display needed
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  try {
    const std::string command = argv[1];
    if (command == "curves") {
      return Curves(ParseFlags(
          argc, argv, 2, {"out", "csv", "title", "y", "x", "window", "size", "level", "max-x"}));
    }
    if (command == "velocities") {
      return Velocities(ParseFlags(argc, argv, 2, {"out", "csv", "title", "size"}));
    }
    throw InputError(command + ": unknown command; use curves or velocities (see --help)");
  } catch (const InputError& error) {
    std::cerr << "asl-figures: " << error.what() << "\n";
    return 2;
  }
}
