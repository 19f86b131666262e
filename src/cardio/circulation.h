/* circulation.h -- the circulation model around the valve: an RCR
 * (three-element) Windkessel downstream and a prescribed left-ventricular
 * pressure upstream (paper, "Fluid-structure interaction"; model.md §S7, §S9).
 *
 * Windkessel. With Q the flow through the valve (ml/s, positive forward),
 *   C dP_wk/dt = Q - P_wk/R_d,     P_ao = P_wk + R_p Q,
 * advanced once per fluid step by backward Euler,
 *   P_wk <- ((C/dt) P_wk + Q) / (C/dt + 1/R_d),  P_ao = P_wk + R_p Q.
 * Pressures in dyn/cm^2, R in dyn s/cm^5, C in cm^5/dyn.
 *
 * Ventricular pressure. Following Yellin's curve as the authors did: control
 * points (t, p) joined linearly, sampled every dt_sample = 5e-6 s over one
 * period T = 0.8 s, smoothed by a periodic convolution with the unit-integral
 * bump (2/(pi w)) cos^2(x/w), w = 2 r/pi, radius r = 0.05 s, and expanded in
 * a Fourier series by the rectangle rule,
 *   p(t) = a_0 + sum_{n=1}^{n_terms} a_n cos(2 pi n t/T) + b_n sin(2 pi n t/T).
 * The coefficients are computed here from the control points (FFTW), so no
 * coefficient file is needed; ibv_fourier_read reads the authors' layout for
 * comparison. Control-point pressures are in mmHg; p(t) is in mmHg. */
#ifndef IBV_CIRCULATION_H
#define IBV_CIRCULATION_H
#include "base/ibv.h"

typedef struct ibv_rcr {
  double R_p, R_d, C; /* proximal, distal resistance; capacitance */
  double P_wk, P_ao;  /* state, dyn/cm^2 */
} ibv_rcr;

typedef enum ibv_load { IBV_LOAD_NORMAL, IBV_LOAD_HYPO, IBV_LOAD_HYPER } ibv_load;

/* Load name (normal, hypotensive, hypertensive) -> ibv_load; IBV_EINPUT for an unknown name. */
int ibv_load_from_name(const char *name, ibv_load *load, ibv_err *err);

/* The paper's Windkessel for a load (model.md §S7), at its initial aortic pressure. */
void ibv_rcr_preset(ibv_rcr *w, ibv_load load);

/* One backward-Euler step of length dt with flow Q (ml/s). */
void ibv_rcr_step(ibv_rcr *w, double Q, double dt);

typedef struct ibv_fourier {
  int n_terms;   /* pairs (a_n, b_n), n = 1..n_terms */
  double period; /* s */
  double a0;
  double *a, *b; /* n_terms each (index n-1) */
} ibv_fourier;

/* The ventricular pressure series of the FSI runs (model.md §S9): the authors' coefficient files
 * hold n = IBV_LV_FOURIER_TERMS pairs (a_n, b_n); their IBAMR reader takes n as the count
 * including a_0, so a run sums a_0 and the first n - 1 = IBV_LV_FOURIER_USED pairs. */
#define IBV_LV_FOURIER_TERMS 600
#define IBV_LV_FOURIER_USED  (IBV_LV_FOURIER_TERMS - 1)

/* Coefficients of the smoothed ventricular pressure of a load (model.md §S9):
 * hypo- and hypertensive scale the two systolic peaks by 0.5 and 2.
 * shift_samples delays the smoothed curve by that many samples: sample i
 * holds the smoothed value at t_{i - shift}. The authors' Matlab
 * convolution ('same' on three concatenated periods) makes sample i hold the
 * value at t_{i+1}, i.e. shift_samples = -1 reproduces their coefficients. */
int ibv_fourier_lv_pressure(ibv_fourier *f, ibv_load load, int n_terms, int shift_samples, ibv_err *err);

/* Read a coefficient file: '#' comment lines, then n, T, a_0 and n lines "a_n b_n". */
int ibv_fourier_read(ibv_fourier *f, const char *path, ibv_err *err);

/* p(t) using the first n_use pairs (n_use <= n_terms). */
double ibv_fourier_eval(const ibv_fourier *f, double t, int n_use);

void ibv_fourier_free(ibv_fourier *f);
#endif
