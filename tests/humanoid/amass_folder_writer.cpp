// `humanoid_amass_folder_writer DIR`: writes the AMASS-like test folder of amass_folder_fixture.hpp
// into DIR, for the command-line test tests/apps/motion_import_folder.cmake.
#include <cstdio>
#include <exception>

#include "tests/humanoid/amass_folder_fixture.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  try {
    mpyr::humanoid::test::write_amass_folder(argv[1]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "amass_folder_writer: %s\n", error.what());
    return 1;
  }
  return 0;
}
