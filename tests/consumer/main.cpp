// Downstream smoke test: returns 0 iff hvsph's public headers work from a consumer project.
#include <cmath>
#include <cstdio>
#include <cstring>

#include <hvsph/hvsph.hpp>

int main() {
  const double w = hvsph::CubicBSpline::value<1>(0.0, 1.0);
  const bool kernel_ok = std::abs(w - 1.0 / 1.5) <= 1e-12;
  const bool version_ok = hvsph::version_string != nullptr && std::strlen(hvsph::version_string) > 0;
  std::printf("hvsph %s: W1(0, 1) = %.17g (%s)\n", version_ok ? hvsph::version_string : "?", w,
              kernel_ok ? "ok" : "WRONG");
  return kernel_ok && version_ok ? 0 : 1;
}
