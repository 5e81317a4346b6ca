/* GENERATED FILE -- DO NOT EDIT.
 * Generated from derivation/model.py by `make generate` (python -m derivation.generate).
 * stamp: a45cea630d21b9e9 (sympy 1.14.0, casadi 3.8.2)
 * Functions (inputs -> outputs, dense column vectors, doubles):
 *   model(x_bar[22], platform[33], params[6]) -> (Y[4]); 159 arithmetic ops
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) model__ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void model__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int model__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int model__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {22, 1, 1};
static const casadi_int casadi_s1[3] = {33, 1, 1};
static const casadi_int casadi_s2[3] = {6, 1, 1};
static const casadi_int casadi_s3[3] = {4, 1, 1};

/* model:(x_bar[22],platform[33],params[6])->(Y[4]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37;
  a00=arg[0]? arg[0][18] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[0]? arg[0][8] : 0;
  a01=(a01*a02);
  a03=arg[1]? arg[1][3] : 0;
  a04=arg[0]? arg[0][11] : 0;
  a03=(a03*a04);
  a01=(a01+a03);
  a03=arg[1]? arg[1][6] : 0;
  a05=arg[0]? arg[0][14] : 0;
  a06=(a03*a05);
  a01=(a01+a06);
  a01=(a00*a01);
  a06=arg[0]? arg[0][0] : 0;
  a07=arg[0]? arg[0][5] : 0;
  a08=(2.*a07);
  a09=arg[0]? arg[0][4] : 0;
  a08=(a08*a09);
  a10=arg[0]? arg[0][2] : 0;
  a11=sin(a10);
  a08=(a08*a11);
  a12=arg[0]? arg[0][1] : 0;
  a13=sin(a12);
  a08=(a08*a13);
  a10=cos(a10);
  a12=cos(a12);
  a14=(a10*a12);
  a15=casadi_sq(a07);
  a16=(a14*a15);
  a17=casadi_sq(a09);
  a18=(a14*a17);
  a16=(a16+a18);
  a08=(a08-a16);
  a08=(a06*a08);
  a16=arg[0]? arg[0][3] : 0;
  a18=(2.*a16);
  a19=(a12*a11);
  a20=(a19*a07);
  a21=(a10*a13);
  a22=(a21*a09);
  a20=(a20+a22);
  a22=(a18*a20);
  a08=(a08-a22);
  a22=arg[1]? arg[1][12] : 0;
  a08=(a08+a22);
  a22=(a21*a06);
  a23=arg[1]? arg[1][25] : 0;
  a24=(a22*a23);
  a08=(a08+a24);
  a24=arg[1]? arg[1][22] : 0;
  a25=arg[1]? arg[1][11] : 0;
  a26=(a21*a16);
  a27=(a14*a09);
  a13=(a11*a13);
  a28=(a13*a07);
  a27=(a27-a28);
  a28=(a27*a06);
  a26=(a26+a28);
  a26=(2.*a26);
  a25=(a25+a26);
  a26=(a11*a06);
  a28=arg[1]? arg[1][21] : 0;
  a29=(a26*a28);
  a25=(a25-a29);
  a29=(a14*a06);
  a30=(a29*a24);
  a25=(a25-a30);
  a30=(a24*a25);
  a08=(a08+a30);
  a30=arg[1]? arg[1][26] : 0;
  a31=(a26*a30);
  a08=(a08+a31);
  a31=arg[1]? arg[1][23] : 0;
  a32=arg[1]? arg[1][10] : 0;
  a33=(a11*a16);
  a34=(a10*a07);
  a35=(a34*a06);
  a33=(a33+a35);
  a33=(-a33);
  a33=(2.*a33);
  a32=(a32+a33);
  a33=(a29*a31);
  a32=(a32+a33);
  a33=(a22*a28);
  a32=(a32-a33);
  a33=(a31*a32);
  a08=(a08-a33);
  a33=arg[2]? arg[2][0] : 0;
  a08=(a08*a33);
  a01=(a01-a08);
  a08=arg[2]? arg[2][5] : 0;
  a03=(a03*a08);
  a03=(a03*a33);
  a01=(a01-a03);
  a03=(a01*a14);
  a35=arg[1]? arg[1][1] : 0;
  a35=(a35*a02);
  a36=arg[1]? arg[1][4] : 0;
  a36=(a36*a04);
  a35=(a35+a36);
  a36=arg[1]? arg[1][7] : 0;
  a37=(a36*a05);
  a35=(a35+a37);
  a35=(a00*a35);
  a37=(a26*a15);
  a34=(a18*a34);
  a37=(a37-a34);
  a34=arg[1]? arg[1][13] : 0;
  a37=(a37+a34);
  a30=(a29*a30);
  a37=(a37+a30);
  a30=arg[1]? arg[1][9] : 0;
  a16=(a14*a16);
  a20=(a20*a06);
  a16=(a16-a20);
  a16=(2.*a16);
  a30=(a30+a16);
  a16=(a22*a24);
  a30=(a30+a16);
  a16=(a26*a31);
  a30=(a30+a16);
  a31=(a31*a30);
  a37=(a37+a31);
  a31=arg[1]? arg[1][24] : 0;
  a22=(a22*a31);
  a37=(a37-a22);
  a25=(a28*a25);
  a37=(a37-a25);
  a37=(a37*a33);
  a35=(a35-a37);
  a36=(a36*a08);
  a36=(a36*a33);
  a35=(a35-a36);
  a36=(a35*a11);
  a03=(a03-a36);
  a36=arg[1]? arg[1][2] : 0;
  a36=(a36*a02);
  a02=arg[1]? arg[1][5] : 0;
  a02=(a02*a04);
  a36=(a36+a02);
  a02=arg[1]? arg[1][8] : 0;
  a05=(a02*a05);
  a36=(a36+a05);
  a00=(a00*a36);
  a36=-2.;
  a36=(a36*a12);
  a36=(a36*a07);
  a36=(a36*a09);
  a36=(a36*a11);
  a15=(a21*a15);
  a17=(a21*a17);
  a15=(a15+a17);
  a36=(a36-a15);
  a36=(a06*a36);
  a18=(a18*a27);
  a36=(a36+a18);
  a18=arg[1]? arg[1][14] : 0;
  a36=(a36+a18);
  a26=(a26*a31);
  a36=(a36-a26);
  a28=(a28*a32);
  a36=(a36+a28);
  a29=(a29*a23);
  a36=(a36-a29);
  a24=(a24*a30);
  a36=(a36-a24);
  a36=(a36*a33);
  a00=(a00-a36);
  a02=(a02*a08);
  a02=(a02*a33);
  a00=(a00-a02);
  a02=(a00*a21);
  a03=(a03+a02);
  a02=arg[0]? arg[0][20] : 0;
  a03=(a03+a02);
  a08=arg[2]? arg[2][4] : 0;
  a36=(a08+a33);
  a03=(a03/a36);
  if (res[0]!=0) res[0][0]=a03;
  a06=(1./a06);
  a06=(a06/a33);
  a33=casadi_sq(a10);
  a33=(a06/a33);
  a14=(a00*a14);
  a21=(a01*a21);
  a14=(a14-a21);
  a33=(a33*a14);
  if (res[0]!=0) res[0][1]=a33;
  a01=(a01*a19);
  a35=(a35*a10);
  a01=(a01+a35);
  a00=(a00*a13);
  a01=(a01+a00);
  a06=(a06*a01);
  a06=(-a06);
  if (res[0]!=0) res[0][2]=a06;
  a03=(a03*a08);
  a03=(a03-a02);
  if (res[0]!=0) res[0][3]=a03;
  return 0;
}

CASADI_SYMBOL_EXPORT int model(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int model_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void model_release(int mem) {
}

CASADI_SYMBOL_EXPORT void model_incref(void) {
}

CASADI_SYMBOL_EXPORT void model_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int model_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int model_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real model_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* model_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_bar";
    case 1: return "platform";
    case 2: return "params";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* model_name_out(casadi_int i) {
  switch (i) {
    case 0: return "Y";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* model_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* model_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int model_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int model_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


