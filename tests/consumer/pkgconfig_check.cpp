// Compiled with nothing but `pkg-config --cflags monopod` and the Boost headers.
#include <monopod/monopod.hpp>
int main() { return 0; }
