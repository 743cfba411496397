// A bus with two signals of the same tag.
#include <monopod/bus.hpp>

int main() {
  using namespace monopod;
#ifdef MONOPOD_FAILTEST
  bus<double, sig::q<1>, sig::q<2>> b;
#else
  bus<double, sig::q<1>, sig::dq<2>> b;
#endif
  (void)b;
  return 0;
}
