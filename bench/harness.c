/* Raw-C timing harness: dlopen the generated library and call one function N times.
 * usage: harness LIB FUNC N [REPEATS] < inputs   (inputs: all input entries as text, in order)
 * line 1: the nanoseconds per call (best of REPEATS, default 5) and the mean of the first output
 *         entry over all calls (a checksum, and it keeps the calls from being optimised away);
 * line 2: the nanoseconds per call of every repeat, in order (for medians and spreads);
 * line 3: every entry of the first output after the last call (%.17g: exact, for checks). */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef long long int casadi_int;
typedef int (*eval_t)(const double **, double **, casadi_int *, double *, int);
typedef int (*work_t)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);
typedef casadi_int (*n_t)(void);
typedef const casadi_int *(*sp_t)(casadi_int);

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

int main(int argc, char **argv) {
  if (argc != 4 && argc != 5) { fprintf(stderr, "usage: harness LIB FUNC N [REPEATS] < inputs\n"); return 2; }
  void *lib = dlopen(argv[1], RTLD_NOW);
  if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
  char name[256];
  eval_t f = (eval_t)dlsym(lib, argv[2]);
  snprintf(name, sizeof name, "%s_work", argv[2]); work_t work = (work_t)dlsym(lib, name);
  snprintf(name, sizeof name, "%s_n_in", argv[2]); n_t n_in = (n_t)dlsym(lib, name);
  snprintf(name, sizeof name, "%s_n_out", argv[2]); n_t n_out = (n_t)dlsym(lib, name);
  snprintf(name, sizeof name, "%s_sparsity_in", argv[2]); sp_t sp_in = (sp_t)dlsym(lib, name);
  snprintf(name, sizeof name, "%s_sparsity_out", argv[2]); sp_t sp_out = (sp_t)dlsym(lib, name);
  if (!f || !work || !n_in || !n_out || !sp_in || !sp_out) { fprintf(stderr, "missing symbols\n"); return 2; }
  long n = atol(argv[3]);
  int reps = argc == 5 ? atoi(argv[4]) : 5;
  if (n < 1 || reps < 1 || reps > 1000) { fprintf(stderr, "need N >= 1 and 1 <= REPEATS <= 1000\n"); return 2; }
  double times[1000];
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  work(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const double **arg = calloc(sz_arg, sizeof *arg);
  double **res = calloc(sz_res, sizeof *res);
  casadi_int *iw = calloc(sz_iw + 1, sizeof *iw);
  double *w = calloc(sz_w + 1, sizeof *w);
  for (casadi_int i = 0; i < n_in(); i++) {
    casadi_int k = nnz(sp_in(i));
    double *a = calloc(k, sizeof *a);
    for (casadi_int j = 0; j < k; j++)
      if (scanf("%lf", &a[j]) != 1) { fprintf(stderr, "not enough inputs\n"); return 2; }
    arg[i] = a;
  }
  for (casadi_int i = 0; i < n_out(); i++) res[i] = calloc(nnz(sp_out(i)), sizeof(double));
  double best = 1e30, sink = 0;
  for (int rep = 0; rep < reps; rep++) {
    double t0 = now();
    for (long k = 0; k < n; k++) { f(arg, res, iw, w, 0); sink += res[0][0]; }
    double dt = (now() - t0) / n;
    times[rep] = dt;
    if (dt < best) best = dt;
  }
  printf("%.3f %.17g\n", best * 1e9, sink / ((double)reps * n));
  for (int rep = 0; rep < reps; rep++) printf("%s%.3f", rep ? " " : "", times[rep] * 1e9);
  printf("\n");
  for (casadi_int j = 0; j < nnz(sp_out(0)); j++) printf("%s%.17g", j ? " " : "", res[0][j]);
  printf("\n");
  return 0;
}
