// `mpyr version`: prints the program version and build options.
#include <iostream>

#include "apps/cli.hpp"

namespace {
const mpyr::cli::Registrar registrar({"version", "print the version and build configuration",
                                      [](CLI::App&) -> mpyr::cli::Run {
                                        return [](const mpyr::cli::Invocation&) {
                                          std::cout << "mpyr 0.1.0 (" << __VERSION__ << ")\n";
                                          return 0;
                                        };
                                      }});
}  // namespace
