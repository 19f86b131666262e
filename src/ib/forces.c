/* forces.c -- spring and target forces F = -dE/dX (forces.h). */
#include "ib/forces.h"

#include <math.h>
#include <string.h>

static double standard_lambda(int law) { return law == IBV_SPRING_EXP_CIRC ? IBV_LAMBDA_CIRC : IBV_LAMBDA_RADIAL; }

double ibv_spring_tension_rate(int law, double kappa, double rest, double lambda, double L) {
  if (law == IBV_SPRING_LINEAR) return kappa * (L - rest);
  double E = L / rest - 1.0;
  return E >= 0.0 ? kappa * expm1(lambda * E) : 0.0;
}

double ibv_spring_energy_rate(int law, double kappa, double rest, double lambda, double L) {
  if (law == IBV_SPRING_LINEAR) return 0.5 * kappa * (L - rest) * (L - rest);
  double E = L / rest - 1.0;
  return E >= 0.0 ? kappa * (rest / lambda * expm1(lambda * E) - (L - rest)) : 0.0;
}

double ibv_spring_tension(int law, double kappa, double rest, double L) {
  return ibv_spring_tension_rate(law, kappa, rest, standard_lambda(law), L);
}

double ibv_spring_energy(int law, double kappa, double rest, double L) {
  return ibv_spring_energy_rate(law, kappa, rest, standard_lambda(law), L);
}

int ibv_structure_forces(const ibv_structure *s, const double *X, int which, double *F, double *energy, ibv_err *err) {
  if (!s || !X || !F) return ibv_fail(err, IBV_EINPUT, "forces: null argument");
  memset(F, 0, 3 * s->n * sizeof(double));
  double E = 0.0;
  if (which & IBV_FORCE_SPRINGS)
    for (size_t e = 0; e < s->ns; e++) {
      int a = s->ends[2 * e], b = s->ends[2 * e + 1];
      double D[3] = {X[3 * b] - X[3 * a], X[3 * b + 1] - X[3 * a + 1], X[3 * b + 2] - X[3 * a + 2]};
      double L = sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]);
      double lam = s->law[e] == IBV_SPRING_EXP_CIRC ? s->lambda_circ : s->lambda_radial;
      E += ibv_spring_energy_rate(s->law[e], s->kappa[e], s->rest[e], lam, L);
      if (L == 0.0) continue;
      double t = ibv_spring_tension_rate(s->law[e], s->kappa[e], s->rest[e], lam, L) / L;
      for (int d = 0; d < 3; d++) {
        F[3 * a + d] += t * D[d];
        F[3 * b + d] -= t * D[d];
      }
    }
  if (which & IBV_FORCE_TARGETS)
    for (size_t q = 0; q < s->nt; q++) {
      int a = s->tindex[q];
      for (int d = 0; d < 3; d++) {
        double dx = s->tX[3 * q + d] - X[3 * a + d];
        F[3 * a + d] += s->tkappa[q] * dx;
        E += 0.5 * s->tkappa[q] * dx * dx;
      }
    }
  if (energy) *energy = E;
  return IBV_OK;
}

long ibv_structure_worst_spring(const ibv_structure *s, const double *X, double *strain) {
  long worst = -1;
  double big = -1.0;
  for (size_t e = 0; e < s->ns; e++) {
    int a = s->ends[2 * e], b = s->ends[2 * e + 1];
    double L = sqrt((X[3 * b] - X[3 * a]) * (X[3 * b] - X[3 * a]) +
                    (X[3 * b + 1] - X[3 * a + 1]) * (X[3 * b + 1] - X[3 * a + 1]) +
                    (X[3 * b + 2] - X[3 * a + 2]) * (X[3 * b + 2] - X[3 * a + 2]));
    double st = s->rest[e] > 0 ? fabs(L / s->rest[e] - 1.0) : L;
    if (!(st <= big)) { /* also catches NaN */
      big = st;
      worst = (long)e;
      if (isnan(st)) break;
    }
  }
  if (strain) *strain = big;
  return worst;
}
