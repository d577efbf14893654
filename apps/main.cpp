// The skyleaf command: a thin shell around cli::run, which tests drive directly.
#include "cli.h"

#include <iostream>

int main(int argc, char** argv) { return skyleaf::cli::run(argc, argv, std::cout, std::cerr); }
