#pragma once
// The top-level parse shared by the front (front.cpp) and every command
// module (cli_common.cpp, run), so that help, version and usage errors read
// the same whichever side handles them.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

namespace vfd::cli {

#ifndef VFD_VERSION
#define VFD_VERSION "unknown"
#endif

/// The top-level `vfd` parser, without its subcommands: description,
/// --version, exactly one subcommand required.
inline void configureTopLevel(CLI::App& app) {
  app.description(
      "vfd: vector field design on planes and surfaces, and the apps that use the field\n"
      "(painterly rendering, hatching, texture synthesis).");
  app.set_version_flag("--version", std::string("vfd ") + VFD_VERSION);
  app.require_subcommand(1);
}

/// `message` on one line: newlines and tabs become spaces.
inline std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

/// Prints "error: <message>" as one line on stderr (after flushing stdout).
inline void printError(const std::string& message) {
  std::fflush(stdout);
  std::cerr << "error: " << oneLine(message) << std::endl;
}

/// Parses argv with `app`. Returns -1 when the command line is to be run;
/// otherwise the exit code, having printed the help or version (stdout, 0)
/// or the usage error (one line naming the subcommand, 2).
inline int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string where = "vfd";
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    printError(where + ": " + e.what() + " (see " + where + " --help)");
    return 2;
  }
  return -1;
}

}  // namespace vfd::cli
