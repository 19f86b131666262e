/* fsi.c -- the cardiac simulation loop of fsi.h. */
#include "cardio/fsi.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/grid.h"
#include "base/h5util.h"
#include "cardio/boxforce.h"
#include "fluid/fluid.h"
#include "ib/ibstep.h"
#include "ib/kernel.h"
#include "ib/spread.h"

struct ibv_fsi {
  ibv_fsi_params p;
  ibv_grid grid;
  ibv_fluid *fluid;
  ibv_box box; /* clamp, straightener, meter; the fluid's state force */
  ibv_ib *ib;  /* NULL without a structure */
  const ibv_structure *s;
  ibv_kernel kernel;
  ibv_rcr rcr;
  ibv_fourier lv; /* mmHg */
  double height;  /* box height H, cm */
  ibv_fsi_state st;
  int simd; /* the interpolation's sums in use (spread.h IBV_SIMD_*), -1 without a structure */
};

void ibv_fsi_params_default(ibv_fsi_params *p) {
  memset(p, 0, sizeof *p);
  p->nx = 48;
  p->half_width = 2.25;
  p->z_lo = -4.0;
  p->dt = 2.4e-5;
  p->rho = 1.0;
  p->mu = 0.04;
  p->load = IBV_LOAD_NORMAL;
  strcpy(p->kernel, "IB_5");
  p->straightener = 1;
  p->meter_radius = 1.25;
  p->meter_z = 0.0;
  p->threads = 2;
  p->fft_estimate = 0;
  p->wisdom_path = NULL;
  p->interp_fused = 1;
}

void ibv_fsi_free(ibv_fsi *f) {
  if (!f) return;
  ibv_ib_free(f->ib);
  ibv_fluid_free(f->fluid);
  ibv_fourier_free(&f->lv);
  free(f);
}

int ibv_fsi_params_check(const ibv_fsi_params *p, ibv_err *err) {
  if (p->nx < 4) return ibv_fail(err, IBV_EINPUT, "nx = %d, expected nx >= 4", p->nx);
  if (!(p->half_width > 0) || !isfinite(p->half_width))
    return ibv_fail(err, IBV_EINPUT, "half_width = %g, expected half_width > 0 (cm)", p->half_width);
  if (!isfinite(p->z_lo)) return ibv_fail(err, IBV_EINPUT, "z_lo = %g, expected a finite number (cm)", p->z_lo);
  if (!(p->dt > 0) || !isfinite(p->dt)) return ibv_fail(err, IBV_EINPUT, "dt = %g, expected dt > 0 (s)", p->dt);
  if (!(p->rho > 0)) return ibv_fail(err, IBV_EINPUT, "rho = %g, expected rho > 0 (g/cm^3)", p->rho);
  if (!(p->mu >= 0)) return ibv_fail(err, IBV_EINPUT, "mu = %g, expected mu >= 0 (poise)", p->mu);
  ibv_kernel k;
  ibv_err e2;
  if (ibv_kernel_from_name(p->kernel, &k, &e2)) return ibv_fail(err, IBV_EINPUT, "kernel: %s", e2.msg);
  if (p->straightener != 0 && p->straightener != 1)
    return ibv_fail(err, IBV_EINPUT, "straightener = %d, expected 0 or 1", p->straightener);
  if (p->interp_fused != 0 && p->interp_fused != 1)
    return ibv_fail(err, IBV_EINPUT, "interp_fused = %d, expected 0 or 1", p->interp_fused);
  if (!(p->meter_radius > 0))
    return ibv_fail(err, IBV_EINPUT, "meter_radius = %g, expected meter_radius > 0 (cm)", p->meter_radius);
  double top = p->z_lo + 2 * p->nx * (2 * p->half_width / p->nx); /* the fluid grid's top */
  if (!(p->meter_z >= p->z_lo) || !(p->meter_z <= top))
    return ibv_fail(err, IBV_EINPUT, "meter_z = %g, expected inside the box, %g <= meter_z <= %g (cm)", p->meter_z,
                    p->z_lo, top);
  if (p->threads < 1) return ibv_fail(err, IBV_EINPUT, "threads = %d, expected threads >= 1", p->threads);
  return IBV_OK;
}

int ibv_fsi_create(ibv_fsi **out, const ibv_fsi_params *p, const ibv_structure *s, ibv_err *err) {
  *out = NULL;
  ibv_err e2;
  if (ibv_fsi_params_check(p, &e2)) return ibv_fail(err, IBV_EINPUT, "fsi: %s", e2.msg);
  ibv_fsi *f = calloc(1, sizeof *f);
  if (!f) return ibv_fail(err, IBV_ENOMEM, "fsi: out of memory");
  f->p = *p;
  f->s = s;
  double L = p->half_width, h = 2 * L / p->nx;
  int n[3] = {p->nx, p->nx, 2 * p->nx}, periodic[3] = {0, 0, 1};
  double lo[3] = {-L, -L, p->z_lo};
  f->height = 4 * L;
  int rc = ibv_grid_init(&f->grid, n, h, lo, periodic, err);
  if (!rc) rc = ibv_kernel_from_name(p->kernel, &f->kernel, err);
  if (!rc) {
    ibv_fluid_params fp;
    ibv_fluid_params_default(&fp);
    fp.rho = p->rho;
    fp.mu = p->mu;
    fp.threads = p->threads;
    fp.fft_estimate = p->fft_estimate;
    fp.wisdom_path = p->wisdom_path;
    rc = ibv_fluid_create(&f->fluid, &f->grid, &fp, err);
  }
  if (!rc) {
    ibv_box_params bp;
    ibv_box_params_default(&bp);
    bp.straightener = p->straightener;
    bp.meter = 1;
    bp.meter_centre[0] = 0;
    bp.meter_centre[1] = 0;
    bp.meter_centre[2] = p->meter_z;
    bp.meter_radius = p->meter_radius;
    rc = ibv_box_init(&f->box, &bp, f->fluid, err);
    if (!rc) ibv_fluid_set_state_force(f->fluid, ibv_box_state_force, &f->box);
  }
  if (!rc && s) rc = ibv_ib_create(&f->ib, f->fluid, s, &f->kernel, err);
  f->simd = -1;
  if (!rc && s) /* FMA where asked and possible, else AVX2 (or SSE): what the library gives */
    f->simd = ibv_ib_set_simd(f->ib, p->interp_fused ? IBV_SIMD_FMA : IBV_SIMD_AVX2);
  if (!rc) rc = ibv_fourier_lv_pressure(&f->lv, p->load, IBV_LV_FOURIER_TERMS, -1, err);
  if (rc) {
    ibv_fsi_free(f);
    return rc;
  }
  ibv_rcr_preset(&f->rcr, p->load);
  f->st.P_ao = f->rcr.P_ao;
  f->st.P_wk = f->rcr.P_wk;
  f->st.P_lv = ibv_fourier_eval(&f->lv, 0, IBV_LV_FOURIER_USED) * IBV_MMHG;
  *out = f;
  return IBV_OK;
}

int ibv_fsi_step(ibv_fsi *f, ibv_err *err) {
  double dt = f->p.dt, t = f->st.t;
  /* the drive: ventricular pressure at t^n against last step's aortic pressure */
  double P_lv = ibv_fourier_eval(&f->lv, t, IBV_LV_FOURIER_USED) * IBV_MMHG;
  double body[3] = {0, 0, (P_lv - f->rcr.P_ao) / f->height};
  int rc;
  if (f->ib) {
    rc = ibv_ib_step(f->ib, dt, body, err);
    f->st.cfl = ibv_ib_last_cfl(f->ib);
  } else {
    ibv_fluid_forcing forcing = {{body[0], body[1], body[2]}, {NULL, NULL, NULL}};
    rc = ibv_fluid_step(f->fluid, dt, &forcing, err);
    double umax = 0;
    for (int c = 0; c < 3 && !rc; c++) {
      const double *u = ibv_fluid_velocity(f->fluid, c);
      for (size_t q = 0; q < ibv_grid_size(&f->grid, c); q++) umax = fmax(umax, fabs(u[q]));
    }
    f->st.cfl = umax * dt / f->grid.h;
  }
  if (rc) return rc;
  double Q = ibv_box_measure(&f->box, f->fluid);
  if (!isfinite(Q))
    return ibv_fail(err, IBV_EBLOWUP, "fsi: step %ld, t = %.6g s: the valve flux is not finite", f->st.step + 1,
                    t + dt);
  ibv_rcr_step(&f->rcr, Q, dt);
  f->st.step++;
  f->st.t = t + dt;
  f->st.P_lv = P_lv;
  f->st.P_ao = f->rcr.P_ao;
  f->st.P_wk = f->rcr.P_wk;
  f->st.Q = Q;
  return IBV_OK;
}

void ibv_fsi_state_get(const ibv_fsi *f, ibv_fsi_state *st) { *st = f->st; }

const double *ibv_fsi_positions(const ibv_fsi *f) { return f->ib ? ibv_ib_positions(f->ib) : NULL; }

const ibv_fsi_params *ibv_fsi_params_get(const ibv_fsi *f) { return &f->p; }
const ibv_structure *ibv_fsi_structure(const ibv_fsi *f) { return f->ib ? f->s : NULL; }
ibv_fluid *ibv_fsi_fluid(const ibv_fsi *f) { return f->fluid; }
ibv_ib *ibv_fsi_ib(ibv_fsi *f) { return f->ib; }
ibv_box *ibv_fsi_box(ibv_fsi *f) { return &f->box; }
ibv_rcr *ibv_fsi_rcr(ibv_fsi *f) { return &f->rcr; }
void ibv_fsi_state_set(ibv_fsi *f, const ibv_fsi_state *st) { f->st = *st; }

/* /fsi: the marker positions and the state attributes. */
static int fill_snapshot(hid_t file, const void *ctx, ibv_err *err) {
  (void)err;
  const ibv_fsi *f = ctx;
  hid_t g = H5Gcreate2(file, "fsi", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) return -1;
  int fail = 0;
  if (f->ib) {
    hsize_t dims[2] = {f->s->n, 3};
    fail |= ibv_h5_write_dataset(g, "X", H5T_NATIVE_DOUBLE, 2, dims, ibv_ib_positions(f->ib));
  }
  if (!fail) {
    const char *name[5] = {"step", "t_s", "P_ao_dyn_cm2", "P_wk_dyn_cm2", "Q_ml_s"};
    double val[5] = {(double)f->st.step, f->st.t, f->st.P_ao, f->st.P_wk, f->st.Q};
    for (int q = 0; q < 5; q++) fail |= ibv_h5_write_attr(g, name[q], H5T_NATIVE_DOUBLE, 1, &val[q]);
  }
  H5Gclose(g);
  return fail ? -1 : 0;
}

int ibv_fsi_write_snapshot(const ibv_fsi *f, const char *path, ibv_err *err) {
  return ibv_h5_write_file(path, fill_snapshot, f, "snapshot", err);
}

size_t ibv_fsi_markers(const ibv_fsi *f) { return f->s ? f->s->n : 0; }
int ibv_fsi_simd(const ibv_fsi *f) { return f->simd; }
void ibv_fsi_get_times(const ibv_fsi *f, ibv_ib_times *ib, ibv_fluid_times *fluid) {
  memset(ib, 0, sizeof *ib);
  if (f->ib) ibv_ib_get_times(f->ib, ib);
  ibv_fluid_get_times(f->fluid, fluid);
}
