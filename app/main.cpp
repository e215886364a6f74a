// ricciquad command-line front end (DESIGN.md §4); subcommands live in app/command_*.cpp.
#include <iostream>
int main() { std::cerr << "ricciquad: the command-line front end is being written\n"; return 1; }
