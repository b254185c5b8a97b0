// The whole-process baseline of `vsl_bench process`: the hand-written Mariner turning circle
// (hand_written_mariner.h), 1000 s at RK4 0.1 s, its series written every second as a CSV to
// the file named on the command line, as `vsl simulate ... -o FILE` writes one.
#include <cmath>
#include <cstdio>

#include "bench/hand_written_mariner.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hand_written_mariner OUTPUT.csv\n");
    return 1;
  }
  std::vector<vsl::bench::MarinerSample> samples;
  vsl::bench::HandWrittenMarinerTurn(-20 * M_PI / 180, 0.1, 1000, &samples, 10);
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out) return 1;
  std::fprintf(out, "t_s,x_m,y_m,psi_deg,r_deg_s,rudder_deg\n");
  for (const auto& s : samples)
    std::fprintf(out, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s[0], s[1], s[2], s[3] * 180 / M_PI,
                 s[4] * 180 / M_PI, s[5] * 180 / M_PI);
  return std::fclose(out) == 0 ? 0 : 1;
}
