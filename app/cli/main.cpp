// asl: the headless command line of Active SLAM Studio. `asl help` lists the commands.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "common/error.h"

namespace {

void PrintHelp() {
  std::printf("asl: Active SLAM Studio from the command line\n\nusage: asl <command> [flags]\n\n");
  for (const asl::cli::Command& command : asl::cli::Commands()) {
    std::printf("  %-14s %s\n", command.name.c_str(), command.summary.c_str());
  }
  std::printf(
      "\nEvery command takes --json and then prints one JSON object on stdout.\n"
      "asl <command> --help shows its flags.\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "help" || words[0] == "--help" || words[0] == "-h") {
    PrintHelp();
    return words.empty() ? 2 : 0;
  }
  // the longest registered name that the first words spell ("bench sim" before "bench")
  const asl::cli::Command* match = nullptr;
  size_t match_words = 0;
  for (const asl::cli::Command& command : asl::cli::Commands()) {
    std::vector<std::string> parts;
    size_t start = 0, space = 0;
    while ((space = command.name.find(' ', start)) != std::string::npos) {
      parts.push_back(command.name.substr(start, space - start));
      start = space + 1;
    }
    parts.push_back(command.name.substr(start));
    if (parts.size() > words.size() || parts.size() <= match_words) continue;
    bool equal = true;
    for (size_t i = 0; i < parts.size(); ++i) equal = equal && parts[i] == words[i];
    if (equal) {
      match = &command;
      match_words = parts.size();
    }
  }
  if (match == nullptr) {
    std::fprintf(stderr, "asl: unknown command '%s' (asl help lists the commands)\n",
                 words[0].c_str());
    return 2;
  }
  std::vector<std::string> rest(words.begin() + static_cast<long>(match_words), words.end());
  if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
    std::printf("asl %s: %s\n\n%s\n", match->name.c_str(), match->summary.c_str(),
                match->usage.c_str());
    return 0;
  }
  try {
    asl::cli::Arguments arguments(match->name, rest);
    return match->run(arguments);
  } catch (const asl::InputError& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "asl %s: failed: %s\n", match->name.c_str(), error.what());
    return 1;
  }
}
