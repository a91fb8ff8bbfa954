// A/B speed of two builds of sim/ in one process (tools/ab/ab.sh builds them): each side pours,
// settles and starts the gas on its own bed, then the two step in alternating slices, so that a
// machine that slows down for a minute slows both. Prints min and median wall s per simulated s.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

extern "C" void setup_A(const char*, double, int);
extern "C" double run_A(int);
extern "C" void setup_B(const char*, double, int);
extern "C" double run_B(int);

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: ab CASE SLICES STEPS DT [swap]\n");
    return 2;
  }
  const char* path = argv[1];
  const int slices = std::atoi(argv[2]), steps = std::atoi(argv[3]);
  const double dt = std::atof(argv[4]);
  // The bed set up second can run faster (memory layout), so ab.sh runs both orders.
  const bool swap = argc > 5 && std::strcmp(argv[5], "swap") == 0;
  if (swap) {
    setup_B(path, dt, 1);
    setup_A(path, dt, 1);
  } else {
    setup_A(path, dt, 1);
    setup_B(path, dt, 1);
  }
  std::vector<double> a, b;
  for (int s = 0; s < slices; ++s) {
    if (s % 2) {
      b.push_back(run_B(steps));
      a.push_back(run_A(steps));
    } else {
      a.push_back(run_A(steps));
      b.push_back(run_B(steps));
    }
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double per = 1.0 / (steps * dt);
  const std::size_t m = a.size() / 2;
  std::printf(
      "%s set up first: A min %.1f median %.1f s/s, B min %.1f median %.1f s/s, "
      "B/A min %.3f median %.3f\n",
      swap ? "B" : "A", a[0] * per, a[m] * per, b[0] * per, b[m] * per, b[0] / a[0], b[m] / a[m]);
}
