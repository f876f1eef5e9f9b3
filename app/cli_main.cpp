#include <cstdio>
int main() { std::puts("crashspeed-cli: being written"); return 0; }
