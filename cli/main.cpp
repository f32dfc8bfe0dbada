#include "cli/commands.h"

int main(int argc, char** argv) { return uavmarl::cli::main_entry(argc, argv); }
