// cgc: NVIDIA's command-line Cg compiler, retargeted to SPIR-V (docs/cgc.md).
#include <iostream>

#include "cgc_driver.h"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  std::vector<std::string> args(argv + 1, argv + argc);
  return cgvk::cgc::runCgc(args, std::cin, std::cout, std::cerr);
}
