// odyn_tire_grid FILE.tir [--camber]: odyn's Magic Formula forces over the grid of
// tools/mf_reference.py --grid (--grid-camber), the independent implementation, as CSV
// Fz,kappa,alpha,Fx,Fy,Mz (or, with camber, Fz,kappa,alpha,gamma,Fx,Fy,Mz,Mx,My with My at
// Vx = 20 m/s as the reference's grid) with round-trip precision. tests/tire/check_magic_formula.py
// compares the two.
#include <cstdio>
#include <cstring>
#include <exception>

#include "odyn/vehicle/MagicFormula.h"
#include "odyn/vehicle/TirFile.h"

int main(int argc, char** argv) {
  const bool camber = argc == 3 && std::strcmp(argv[2], "--camber") == 0;
  if (argc != 2 && !camber) {
    std::fprintf(stderr, "usage: odyn_tire_grid FILE.tir [--camber]\n");
    return 2;
  }
  try {
    const odyn::TirData d = odyn::readTirFile(argv[1]);
    std::printf(camber ? "Fz,kappa,alpha,gamma,Fx,Fy,Mz,Mx,My\n" : "Fz,kappa,alpha,Fx,Fy,Mz\n");
    for (double f : {0.3, 0.7, 1.0, 1.5, 2.0})
      for (double kappa : {-0.3, -0.1, -0.02, 0.0, 0.01, 0.05, 0.15, 0.5})
        for (double alpha : {-0.25, -0.08, -0.01, 0.0, 0.005, 0.04, 0.12, 0.3}) {
          const double Fz = f * d.mf.FNOMIN;
          if (!camber) {
            const odyn::SlipForces s = odyn::magicFormula(d.mf, Fz, kappa, alpha);
            std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", Fz, kappa, alpha, s.Fx, s.Fy, s.Mz);
            continue;
          }
          for (double gamma : {-0.1, -0.04, 0.0, 0.05}) {
            const odyn::SlipForces s = odyn::magicFormula(d.mf, Fz, kappa, alpha, 1.0, 1.0, gamma);
            const double Mx = odyn::overturningMoment(d.mf, Fz, s.Fy, gamma);
            const double My = odyn::rollingResistanceMoment(d.mf, Fz, s.Fx, gamma, 20.0);
            std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", Fz, kappa, alpha, gamma, s.Fx, s.Fy,
                        s.Mz, Mx, My);
          }
        }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
