#include "app/cli.hpp"

int main(int argc, char** argv) { return orbit::app::runCli(argc, argv); }
