#pragma once
// The front of `vfd`: knows every command by name, summary and module (the
// table app/CMakeLists.txt generates from its vfd_command() calls), prints
// `vfd --version` and `vfd --help`, and hands the whole command line to the
// named command's module, whose vfd_command_main (module_main.cpp) parses it
// with the command's full option set (cli_common.hpp, registerCommand).
namespace vfd::cli {

/// Parses argv up to the command name; runs the command's module. Returns the
/// exit code (cli_common.hpp's ExitCode).
int dispatch(int argc, char** argv);

}  // namespace vfd::cli
