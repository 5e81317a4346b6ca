/* Raw-C closed loop: the same sequence of fused chunk calls as tethered_sim.sim.loop, without Python.
 *
 * usage: loop LIB FUNC DATA OUT [REPEATS]
 *   FUNC  the continuous-mode chunk function (chunk_continuous): inputs x, c, exo_a, exo_b, exo_c,
 *         noise, par, dt; outputs x_next, c_next, log, code, diag (tethered_sim/sim.py layouts)
 *   DATA  float64, native byte order, written by bench/bench.py:
 *         x0[NX] c0[NC] par[NPAR] dt n_steps chunk E_int[(n_pad+1)*NE] E_half[n_pad*NE] errors[n_pad*NN]
 *         with n_pad = ceil(n_steps / chunk) * chunk; NX, NC, NE, NN, NPAR come from the
 *         function's sparsity and are checked against the file size.
 *   OUT   float64: the final x[NX], c[NC] (last column of the last call, as in the Python loop),
 *         then stop_code and stop_step.
 * Prints the seconds of every repeat (loop only: no file reading, no allocation) on one line.
 *
 * Each call gets x, c of the previous call's last column; exo_a = E_int[k:k+chunk],
 * exo_b = E_half[k:k+chunk], exo_c = E_int[k+1:k+chunk+1], noise = errors[k:k+chunk], par and dt
 * repeated chunk times; it stops at the first step k < n_steps whose code is non-zero. */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef long long int casadi_int;
typedef int (*eval_t)(const double **, double **, casadi_int *, double *, int);
typedef int (*work_t)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);
typedef casadi_int (*n_t)(void);
typedef const casadi_int *(*sp_t)(casadi_int);

enum { IN_X, IN_C, IN_EXO_A, IN_EXO_B, IN_EXO_C, IN_NOISE, IN_PAR, IN_DT, N_IN };
enum { OUT_X, OUT_C, OUT_LOG, OUT_CODE, OUT_DIAG, N_OUT };

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static casadi_int nnz(const casadi_int *sp) {
  casadi_int ncol = sp[1];
  if (sp[2]) return sp[0] * ncol; /* dense flag */
  return sp[2 + ncol];
}

static void *sym(void *lib, const char *func, const char *suffix) {
  char name[256];
  snprintf(name, sizeof name, "%s%s", func, suffix);
  void *p = dlsym(lib, name);
  if (!p) { fprintf(stderr, "missing symbol %s\n", name); exit(2); }
  return p;
}

static double *read_all(const char *path, long *count) {
  FILE *fp = fopen(path, "rb");
  if (!fp) { perror(path); exit(2); }
  fseek(fp, 0, SEEK_END);
  long bytes = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  double *buf = malloc(bytes);
  if (!buf || fread(buf, 1, bytes, fp) != (size_t)bytes) { fprintf(stderr, "cannot read %s\n", path); exit(2); }
  fclose(fp);
  *count = bytes / (long)sizeof(double);
  return buf;
}

int main(int argc, char **argv) {
  if (argc != 5 && argc != 6) { fprintf(stderr, "usage: loop LIB FUNC DATA OUT [REPEATS]\n"); return 2; }
  int reps = argc == 6 ? atoi(argv[5]) : 5;
  if (reps < 1) { fprintf(stderr, "REPEATS must be >= 1\n"); return 2; }
  void *lib = dlopen(argv[1], RTLD_NOW);
  if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
  const char *fn = argv[2];
  eval_t f = (eval_t)sym(lib, fn, "");
  work_t work = (work_t)sym(lib, fn, "_work");
  sp_t sp_in = (sp_t)sym(lib, fn, "_sparsity_in");
  sp_t sp_out = (sp_t)sym(lib, fn, "_sparsity_out");
  if (((n_t)sym(lib, fn, "_n_in"))() != N_IN || ((n_t)sym(lib, fn, "_n_out"))() != N_OUT) {
    fprintf(stderr, "%s: expected %d inputs and %d outputs\n", fn, N_IN, N_OUT);
    return 2;
  }

  /* sizes per step, from the sparsity (chunk steps per call) */
  casadi_int nx = nnz(sp_in(IN_X)), nc = nnz(sp_in(IN_C)), chunk = nnz(sp_in(IN_DT));
  casadi_int ne = nnz(sp_in(IN_EXO_A)) / chunk, nn = nnz(sp_in(IN_NOISE)) / chunk;
  casadi_int npar = nnz(sp_in(IN_PAR)) / chunk;
  casadi_int nlog = nnz(sp_out(OUT_LOG)) / chunk, ndiag = nnz(sp_out(OUT_DIAG)) / chunk;

  long count;
  double *data = read_all(argv[3], &count);
  const double *x0 = data, *c0 = x0 + nx, *par = c0 + nc, *hdr = par + npar;
  double dt = hdr[0];
  long n_steps = (long)hdr[1];
  if ((casadi_int)hdr[2] != chunk) { fprintf(stderr, "data chunk %g != function chunk %lld\n", hdr[2], chunk); return 2; }
  long n_chunks = (n_steps + chunk - 1) / chunk, n_pad = n_chunks * chunk;
  const double *E_int = hdr + 3, *E_half = E_int + (n_pad + 1) * ne, *errors = E_half + n_pad * ne;
  if (errors + n_pad * nn != data + count) { fprintf(stderr, "data file size does not match the layout\n"); return 2; }

  /* the same buffers the Python loop binds: par and dt repeated, logs for the whole run */
  double *par_rep = malloc(chunk * npar * sizeof(double)), *dt_rep = malloc(chunk * sizeof(double));
  for (casadi_int i = 0; i < chunk; i++) {
    memcpy(par_rep + i * npar, par, npar * sizeof(double));
    dt_rep[i] = dt;
  }
  double *x = malloc(nx * sizeof(double)), *c = malloc(nc * sizeof(double));
  double *x_next = malloc(chunk * nx * sizeof(double)), *c_next = malloc(chunk * nc * sizeof(double));
  double *logs = calloc(n_pad * nlog, sizeof(double)), *codes = calloc(n_pad, sizeof(double));
  double *diags = calloc(n_pad * ndiag, sizeof(double));
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const double **arg = calloc(sz_arg, sizeof *arg);
  double **res = calloc(sz_res, sizeof *res);
  casadi_int *iw = calloc(sz_iw + 1, sizeof *iw);
  double *w = calloc(sz_w + 1, sizeof *w);

  double stop_code = 0, stop_step = (double)n_steps;
  for (int rep = 0; rep < reps; rep++) {
    memcpy(x, x0, nx * sizeof(double));
    memcpy(c, c0, nc * sizeof(double));
    stop_code = 0;
    stop_step = (double)n_steps;
    double t0 = now();
    for (long j = 0; j < n_chunks; j++) {
      long k = j * chunk;
      arg[IN_X] = x; arg[IN_C] = c;
      arg[IN_EXO_A] = E_int + k * ne;
      arg[IN_EXO_B] = E_half + k * ne;
      arg[IN_EXO_C] = E_int + (k + 1) * ne;
      arg[IN_NOISE] = errors + k * nn;
      arg[IN_PAR] = par_rep; arg[IN_DT] = dt_rep;
      res[OUT_X] = x_next; res[OUT_C] = c_next;
      res[OUT_LOG] = logs + k * nlog;
      res[OUT_CODE] = codes + k;
      res[OUT_DIAG] = diags + k * ndiag;
      if (f(arg, res, iw, w, 0)) { fprintf(stderr, "%s failed at chunk %ld\n", fn, j); return 1; }
      long end = k + chunk < n_steps ? k + chunk : n_steps;   /* padding steps are ignored */
      long hit = -1;
      for (long i = k; i < end; i++)
        if (codes[i] != 0) { hit = i; break; }
      if (hit >= 0) { stop_code = codes[hit]; stop_step = (double)hit; break; }
      memcpy(x, x_next + (chunk - 1) * nx, nx * sizeof(double));
      memcpy(c, c_next + (chunk - 1) * nc, nc * sizeof(double));
    }
    printf("%s%.9f", rep ? " " : "", now() - t0);
  }
  printf("\n");

  FILE *out = fopen(argv[4], "wb");
  if (!out) { perror(argv[4]); return 2; }
  fwrite(x_next + (chunk - 1) * nx, sizeof(double), nx, out);
  fwrite(c_next + (chunk - 1) * nc, sizeof(double), nc, out);
  fwrite(&stop_code, sizeof(double), 1, out);
  fwrite(&stop_step, sizeof(double), 1, out);
  fclose(out);
  return 0;
}
