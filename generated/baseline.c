/* GENERATED FILE -- DO NOT EDIT.
 * Generated from derivation/baseline.py by `make generate` (python -m derivation.generate).
 * stamp: a45cea630d21b9e9 (sympy 1.14.0, casadi 3.8.2)
 * Functions (inputs -> outputs, dense column vectors, doubles):
 *   baseline(x_bar[22], platform[33], yd[21], gains[21], params[6], f_L_hat[1]) -> (u[5]); 312 arithmetic ops
 *   faithful_baseline(x_bar[22], platform[33], yd[21], gains[21], params[6], f_L_hat[1], s_cart[3]) -> (u[5], e_cart[3]); 224 arithmetic ops
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) baseline__ ## ID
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
#define casadi_f1 CASADI_PREFIX(f1)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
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
CASADI_SYMBOL_EXPORT void baseline__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int baseline__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int baseline__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {22, 1, 1};
static const casadi_int casadi_s1[3] = {33, 1, 1};
static const casadi_int casadi_s2[3] = {21, 1, 1};
static const casadi_int casadi_s3[3] = {6, 1, 1};
static const casadi_int casadi_s4[3] = {1, 1, 1};
static const casadi_int casadi_s5[3] = {5, 1, 1};
static const casadi_int casadi_s6[3] = {3, 1, 1};

/* baseline:(x_bar[22],platform[33],yd[21],gains[21],params[6],f_L_hat)->(u[5]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[1]? arg[1][22] : 0;
  a03=arg[1]? arg[1][11] : 0;
  a04=arg[1]? arg[1][21] : 0;
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[0]? arg[0][2] : 0;
  a07=sin(a06);
  a08=(a05*a07);
  a09=(a04*a08);
  a06=cos(a06);
  a10=arg[0]? arg[0][1] : 0;
  a11=cos(a10);
  a12=(a06*a11);
  a13=(a05*a12);
  a14=(a02*a13);
  a09=(a09+a14);
  a03=(a03-a09);
  a09=arg[0]? arg[0][3] : 0;
  a10=sin(a10);
  a14=(a06*a10);
  a15=(a09*a14);
  a16=arg[0]? arg[0][4] : 0;
  a17=(a16*a12);
  a18=arg[0]? arg[0][5] : 0;
  a10=(a07*a10);
  a10=(a18*a10);
  a17=(a17-a10);
  a17=(a05*a17);
  a15=(a15+a17);
  a17=(2.*a15);
  a03=(a03+a17);
  a17=(a02*a03);
  a10=arg[1]? arg[1][23] : 0;
  a19=arg[1]? arg[1][10] : 0;
  a20=(a10*a13);
  a21=(a05*a14);
  a22=(a04*a21);
  a20=(a20-a22);
  a19=(a19+a20);
  a20=(a09*a07);
  a06=(a18*a06);
  a06=(a05*a06);
  a20=(a20+a06);
  a06=(-a20);
  a06=(2.*a06);
  a19=(a19+a06);
  a06=(a10*a19);
  a17=(a17-a06);
  a06=arg[1]? arg[1][12] : 0;
  a17=(a17+a06);
  a06=arg[1]? arg[1][25] : 0;
  a22=(a06*a21);
  a23=arg[1]? arg[1][26] : 0;
  a24=(a23*a08);
  a22=(a22+a24);
  a17=(a17+a22);
  a22=arg[2]? arg[2][2] : 0;
  a24=arg[2]? arg[2][10] : 0;
  a25=cos(a24);
  a26=arg[2]? arg[2][5] : 0;
  a27=cos(a26);
  a28=(a25*a27);
  a29=(a22*a28);
  a30=arg[2]? arg[2][0] : 0;
  a31=arg[2]? arg[2][7] : 0;
  a26=sin(a26);
  a32=(a25*a26);
  a33=(a31*a32);
  a34=arg[2]? arg[2][12] : 0;
  a24=sin(a24);
  a27=(a24*a27);
  a35=(a34*a27);
  a33=(a33+a35);
  a33=(a30*a33);
  a29=(a29-a33);
  a33=arg[2]? arg[2][1] : 0;
  a35=(2.*a33);
  a36=arg[2]? arg[2][6] : 0;
  a37=(a36*a32);
  a38=arg[2]? arg[2][11] : 0;
  a39=(a38*a27);
  a37=(a37+a39);
  a39=(a35*a37);
  a29=(a29-a39);
  a39=(2.*a36);
  a39=(a39*a38);
  a26=(a24*a26);
  a40=(a39*a26);
  a41=casadi_sq(a36);
  a42=(a41*a28);
  a40=(a40-a42);
  a42=casadi_sq(a38);
  a43=(a42*a28);
  a40=(a40-a43);
  a40=(a30*a40);
  a29=(a29+a40);
  a40=arg[3]? arg[3][0] : 0;
  a43=(a30*a28);
  a43=(a43-a13);
  a40=(a40*a43);
  a29=(a29+a40);
  a40=arg[3]? arg[3][3] : 0;
  a43=(a33*a28);
  a37=(a30*a37);
  a43=(a43-a37);
  a37=(a09*a12);
  a16=(a16*a14);
  a11=(a07*a11);
  a18=(a18*a11);
  a16=(a16+a18);
  a16=(a05*a16);
  a37=(a37-a16);
  a43=(a43-a37);
  a40=(a40*a43);
  a29=(a29+a40);
  a17=(a17+a29);
  a29=(a01*a17);
  a40=arg[1]? arg[1][1] : 0;
  a43=arg[1]? arg[1][9] : 0;
  a16=(a02*a21);
  a18=(a10*a08);
  a16=(a16+a18);
  a43=(a43+a16);
  a37=(2.*a37);
  a43=(a43+a37);
  a10=(a10*a43);
  a03=(a04*a03);
  a10=(a10-a03);
  a03=arg[1]? arg[1][13] : 0;
  a10=(a10+a03);
  a23=(a23*a13);
  a03=arg[1]? arg[1][24] : 0;
  a37=(a03*a21);
  a23=(a23-a37);
  a10=(a10+a23);
  a23=(a42*a24);
  a23=(a30*a23);
  a37=(a22*a24);
  a16=(a34*a25);
  a16=(a30*a16);
  a37=(a37+a16);
  a25=(a38*a25);
  a16=(a35*a25);
  a37=(a37+a16);
  a23=(a23-a37);
  a37=arg[3]? arg[3][1] : 0;
  a16=(a30*a24);
  a16=(a08-a16);
  a37=(a37*a16);
  a23=(a23+a37);
  a37=arg[3]? arg[3][4] : 0;
  a24=(a33*a24);
  a25=(a30*a25);
  a24=(a24+a25);
  a20=(a20-a24);
  a37=(a37*a20);
  a23=(a23+a37);
  a10=(a10+a23);
  a23=(a40*a10);
  a29=(a29+a23);
  a23=arg[1]? arg[1][2] : 0;
  a04=(a04*a19);
  a02=(a02*a43);
  a04=(a04-a02);
  a02=arg[1]? arg[1][14] : 0;
  a04=(a04+a02);
  a03=(a03*a08);
  a06=(a06*a13);
  a03=(a03+a06);
  a04=(a04-a03);
  a03=(a22*a32);
  a31=(a31*a28);
  a34=(a34*a26);
  a31=(a31-a34);
  a31=(a30*a31);
  a03=(a03+a31);
  a36=(a36*a28);
  a38=(a38*a26);
  a36=(a36-a38);
  a35=(a35*a36);
  a03=(a03+a35);
  a41=(a41*a32);
  a39=(a39*a27);
  a41=(a41+a39);
  a42=(a42*a32);
  a41=(a41+a42);
  a41=(a30*a41);
  a03=(a03-a41);
  a41=arg[3]? arg[3][2] : 0;
  a42=(a30*a32);
  a42=(a42-a21);
  a41=(a41*a42);
  a03=(a03+a41);
  a41=arg[3]? arg[3][5] : 0;
  a32=(a33*a32);
  a36=(a30*a36);
  a32=(a32+a36);
  a32=(a32-a15);
  a41=(a41*a32);
  a03=(a03+a41);
  a04=(a04+a03);
  a03=(a23*a04);
  a29=(a29+a03);
  a29=(a00*a29);
  a03=arg[2]? arg[2][15] : 0;
  a01=(a01*a12);
  a40=(a40*a07);
  a01=(a01-a40);
  a23=(a23*a14);
  a01=(a01+a23);
  a01=(a03*a01);
  a29=(a29+a01);
  a01=arg[0]? arg[0][8] : 0;
  a23=(a29*a01);
  a40=arg[1]? arg[1][3] : 0;
  a41=(a40*a17);
  a32=arg[1]? arg[1][4] : 0;
  a15=(a32*a10);
  a41=(a41+a15);
  a15=arg[1]? arg[1][5] : 0;
  a36=(a15*a04);
  a41=(a41+a36);
  a41=(a00*a41);
  a40=(a40*a12);
  a32=(a32*a07);
  a40=(a40-a32);
  a15=(a15*a14);
  a40=(a40+a15);
  a40=(a03*a40);
  a41=(a41+a40);
  a40=arg[0]? arg[0][11] : 0;
  a15=(a41*a40);
  a23=(a23+a15);
  a15=arg[1]? arg[1][6] : 0;
  a17=(a15*a17);
  a32=arg[1]? arg[1][7] : 0;
  a10=(a32*a10);
  a17=(a17+a10);
  a10=arg[1]? arg[1][8] : 0;
  a04=(a10*a04);
  a17=(a17+a04);
  a04=arg[4]? arg[4][5] : 0;
  a17=(a17+a04);
  a00=(a00*a17);
  a15=(a15*a12);
  a32=(a32*a07);
  a15=(a15-a32);
  a10=(a10*a14);
  a15=(a15+a10);
  a15=(a03*a15);
  a00=(a00+a15);
  a15=arg[0]? arg[0][14] : 0;
  a10=(a00*a15);
  a23=(a23+a10);
  if (res[0]!=0) res[0][0]=a23;
  a23=arg[0]? arg[0][16] : 0;
  a10=arg[4]? arg[4][3] : 0;
  a14=arg[0]? arg[0][17] : 0;
  a10=(a10*a14);
  a32=(a23*a10);
  a07=arg[4]? arg[4][2] : 0;
  a07=(a07*a23);
  a12=(a14*a07);
  a32=(a32-a12);
  a12=arg[3]? arg[3][6] : 0;
  a17=5.0000000000000000e-01;
  a04=casadi_sq(a29);
  a36=casadi_sq(a41);
  a04=(a04+a36);
  a36=casadi_sq(a00);
  a04=(a04+a36);
  a04=sqrt(a04);
  a29=(a29/a04);
  a36=arg[0]? arg[0][7] : 0;
  a42=(a29*a36);
  a41=(a41/a04);
  a21=arg[0]? arg[0][10] : 0;
  a39=(a41*a21);
  a42=(a42+a39);
  a00=(a00/a04);
  a04=arg[0]? arg[0][13] : 0;
  a39=(a00*a04);
  a42=(a42+a39);
  a39=arg[2]? arg[2][18] : 0;
  a27=cos(a39);
  a35=(a27*a00);
  a38=casadi_sq(a35);
  a39=sin(a39);
  a26=(a39*a00);
  a28=casadi_sq(a26);
  a38=(a38+a28);
  a39=(a39*a41);
  a27=(a27*a29);
  a39=(a39+a27);
  a27=casadi_sq(a39);
  a38=(a38+a27);
  a38=sqrt(a38);
  a35=(a35/a38);
  a27=(a00*a35);
  a39=(a39/a38);
  a28=(a29*a39);
  a27=(a27+a28);
  a28=(a40*a27);
  a31=(a41*a39);
  a26=(a26/a38);
  a38=(a00*a26);
  a31=(a31+a38);
  a38=(a01*a31);
  a28=(a28-a38);
  a38=(a29*a26);
  a34=(a41*a35);
  a38=(a38-a34);
  a34=(a15*a38);
  a28=(a28+a34);
  a42=(a42-a28);
  a42=(a17*a42);
  a12=(a12*a42);
  a42=arg[3]? arg[3][9] : 0;
  a28=arg[0]? arg[0][15] : 0;
  a42=(a42*a28);
  a12=(a12+a42);
  a32=(a32-a12);
  if (res[0]!=0) res[0][1]=a32;
  a32=arg[4]? arg[4][1] : 0;
  a32=(a32*a28);
  a12=(a14*a32);
  a10=(a28*a10);
  a12=(a12-a10);
  a10=arg[3]? arg[3][7] : 0;
  a01=(a35*a01);
  a40=(a26*a40);
  a01=(a01+a40);
  a15=(a39*a15);
  a01=(a01-a15);
  a15=arg[0]? arg[0][6] : 0;
  a29=(a15*a29);
  a40=arg[0]? arg[0][9] : 0;
  a41=(a40*a41);
  a29=(a29+a41);
  a41=arg[0]? arg[0][12] : 0;
  a00=(a41*a00);
  a29=(a29+a00);
  a01=(a01-a29);
  a01=(a17*a01);
  a10=(a10*a01);
  a01=arg[3]? arg[3][10] : 0;
  a01=(a01*a23);
  a10=(a10+a01);
  a12=(a12-a10);
  if (res[0]!=0) res[0][2]=a12;
  a28=(a28*a07);
  a23=(a23*a32);
  a28=(a28-a23);
  a23=arg[3]? arg[3][8] : 0;
  a27=(a27*a40);
  a31=(a31*a15);
  a27=(a27-a31);
  a38=(a38*a41);
  a27=(a27+a38);
  a36=(a36*a35);
  a21=(a21*a26);
  a36=(a36+a21);
  a04=(a04*a39);
  a36=(a36-a04);
  a27=(a27-a36);
  a17=(a17*a27);
  a23=(a23*a17);
  a17=arg[3]? arg[3][11] : 0;
  a17=(a17*a14);
  a23=(a23+a17);
  a28=(a28-a23);
  if (res[0]!=0) res[0][3]=a28;
  a28=arg[4]? arg[4][4] : 0;
  a23=arg[3]? arg[3][12] : 0;
  a30=(a30-a05);
  a23=(a23*a30);
  a22=(a22+a23);
  a23=arg[3]? arg[3][13] : 0;
  a33=(a33-a09);
  a23=(a23*a33);
  a22=(a22+a23);
  a28=(a28*a22);
  a28=(a28-a03);
  a22=arg[3]? arg[3][14] : 0;
  a23=arg[5]? arg[5][0] : 0;
  a03=(a03-a23);
  a22=(a22*a03);
  a28=(a28-a22);
  if (res[0]!=0) res[0][4]=a28;
  return 0;
}

CASADI_SYMBOL_EXPORT int baseline(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int baseline_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void baseline_release(int mem) {
}

CASADI_SYMBOL_EXPORT void baseline_incref(void) {
}

CASADI_SYMBOL_EXPORT void baseline_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int baseline_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int baseline_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real baseline_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* baseline_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_bar";
    case 1: return "platform";
    case 2: return "yd";
    case 3: return "gains";
    case 4: return "params";
    case 5: return "f_L_hat";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* baseline_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* baseline_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* baseline_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int baseline_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int baseline_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* faithful_baseline:(x_bar[22],platform[33],yd[21],gains[21],params[6],f_L_hat,s_cart[3])->(u[5],e_cart[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32;
  a00=arg[4]? arg[4][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=arg[3]? arg[3][0] : 0;
  a03=arg[2]? arg[2][0] : 0;
  a04=arg[2]? arg[2][10] : 0;
  a05=cos(a04);
  a06=arg[2]? arg[2][5] : 0;
  a07=cos(a06);
  a08=(a05*a07);
  a09=(a03*a08);
  a10=arg[0]? arg[0][0] : 0;
  a11=arg[0]? arg[0][2] : 0;
  a12=cos(a11);
  a13=arg[0]? arg[0][1] : 0;
  a14=cos(a13);
  a15=(a12*a14);
  a16=(a10*a15);
  a09=(a09-a16);
  a02=(a02*a09);
  a16=arg[3]? arg[3][3] : 0;
  a17=arg[2]? arg[2][1] : 0;
  a18=(a17*a08);
  a19=arg[2]? arg[2][6] : 0;
  a06=sin(a06);
  a20=(a05*a06);
  a21=(a19*a20);
  a22=arg[2]? arg[2][11] : 0;
  a04=sin(a04);
  a07=(a04*a07);
  a07=(a22*a07);
  a21=(a21+a07);
  a21=(a03*a21);
  a18=(a18-a21);
  a21=arg[0]? arg[0][3] : 0;
  a07=(a21*a15);
  a23=arg[0]? arg[0][4] : 0;
  a13=sin(a13);
  a24=(a12*a13);
  a25=(a23*a24);
  a26=arg[0]? arg[0][5] : 0;
  a11=sin(a11);
  a14=(a11*a14);
  a14=(a26*a14);
  a25=(a25+a14);
  a25=(a10*a25);
  a07=(a07-a25);
  a18=(a18-a07);
  a16=(a16*a18);
  a02=(a02+a16);
  a16=arg[3]? arg[3][6] : 0;
  a18=arg[6]? arg[6][0] : 0;
  a16=(a16*a18);
  a02=(a02+a16);
  a16=(a01*a02);
  a18=arg[1]? arg[1][1] : 0;
  a07=arg[3]? arg[3][1] : 0;
  a25=(a10*a11);
  a14=(a03*a04);
  a25=(a25-a14);
  a07=(a07*a25);
  a14=arg[3]? arg[3][4] : 0;
  a27=(a21*a11);
  a12=(a26*a12);
  a12=(a10*a12);
  a27=(a27+a12);
  a12=(a17*a04);
  a05=(a22*a05);
  a05=(a03*a05);
  a12=(a12+a05);
  a27=(a27-a12);
  a14=(a14*a27);
  a07=(a07+a14);
  a14=arg[3]? arg[3][7] : 0;
  a27=arg[6]? arg[6][1] : 0;
  a14=(a14*a27);
  a07=(a07+a14);
  a14=(a18*a07);
  a16=(a16+a14);
  a14=arg[1]? arg[1][2] : 0;
  a27=arg[3]? arg[3][2] : 0;
  a12=(a03*a20);
  a05=(a10*a24);
  a12=(a12-a05);
  a27=(a27*a12);
  a05=arg[3]? arg[3][5] : 0;
  a20=(a17*a20);
  a19=(a19*a08);
  a04=(a04*a06);
  a22=(a22*a04);
  a19=(a19-a22);
  a19=(a03*a19);
  a20=(a20+a19);
  a19=(a21*a24);
  a23=(a23*a15);
  a13=(a11*a13);
  a26=(a26*a13);
  a23=(a23-a26);
  a23=(a10*a23);
  a19=(a19+a23);
  a20=(a20-a19);
  a05=(a05*a20);
  a27=(a27+a05);
  a05=arg[3]? arg[3][8] : 0;
  a20=arg[6]? arg[6][2] : 0;
  a05=(a05*a20);
  a27=(a27+a05);
  a05=(a14*a27);
  a16=(a16+a05);
  a16=(a00*a16);
  a05=arg[2]? arg[2][15] : 0;
  a01=(a01*a15);
  a18=(a18*a11);
  a01=(a01-a18);
  a14=(a14*a24);
  a01=(a01+a14);
  a01=(a05*a01);
  a16=(a16+a01);
  a01=arg[0]? arg[0][8] : 0;
  a14=(a16*a01);
  a18=arg[1]? arg[1][3] : 0;
  a20=(a18*a02);
  a19=arg[1]? arg[1][4] : 0;
  a23=(a19*a07);
  a20=(a20+a23);
  a23=arg[1]? arg[1][5] : 0;
  a26=(a23*a27);
  a20=(a20+a26);
  a20=(a00*a20);
  a18=(a18*a15);
  a19=(a19*a11);
  a18=(a18-a19);
  a23=(a23*a24);
  a18=(a18+a23);
  a18=(a05*a18);
  a20=(a20+a18);
  a18=arg[0]? arg[0][11] : 0;
  a23=(a20*a18);
  a14=(a14+a23);
  a23=arg[1]? arg[1][6] : 0;
  a02=(a23*a02);
  a19=arg[1]? arg[1][7] : 0;
  a07=(a19*a07);
  a02=(a02+a07);
  a07=arg[1]? arg[1][8] : 0;
  a27=(a07*a27);
  a02=(a02+a27);
  a27=arg[4]? arg[4][5] : 0;
  a02=(a02+a27);
  a00=(a00*a02);
  a23=(a23*a15);
  a19=(a19*a11);
  a23=(a23-a19);
  a07=(a07*a24);
  a23=(a23+a07);
  a23=(a05*a23);
  a00=(a00+a23);
  a23=arg[0]? arg[0][14] : 0;
  a07=(a00*a23);
  a14=(a14+a07);
  if (res[0]!=0) res[0][0]=a14;
  a14=arg[0]? arg[0][16] : 0;
  a07=arg[4]? arg[4][3] : 0;
  a24=arg[0]? arg[0][17] : 0;
  a07=(a07*a24);
  a19=(a14*a07);
  a11=arg[4]? arg[4][2] : 0;
  a11=(a11*a14);
  a15=(a24*a11);
  a19=(a19-a15);
  a15=arg[3]? arg[3][9] : 0;
  a02=5.0000000000000000e-01;
  a27=casadi_sq(a16);
  a26=casadi_sq(a20);
  a27=(a27+a26);
  a26=casadi_sq(a00);
  a27=(a27+a26);
  a27=sqrt(a27);
  a16=(a16/a27);
  a26=arg[0]? arg[0][7] : 0;
  a13=(a16*a26);
  a20=(a20/a27);
  a22=arg[0]? arg[0][10] : 0;
  a04=(a20*a22);
  a13=(a13+a04);
  a00=(a00/a27);
  a27=arg[0]? arg[0][13] : 0;
  a04=(a00*a27);
  a13=(a13+a04);
  a04=arg[2]? arg[2][18] : 0;
  a06=cos(a04);
  a08=(a06*a00);
  a28=casadi_sq(a08);
  a04=sin(a04);
  a29=(a04*a00);
  a30=casadi_sq(a29);
  a28=(a28+a30);
  a04=(a04*a20);
  a06=(a06*a16);
  a04=(a04+a06);
  a06=casadi_sq(a04);
  a28=(a28+a06);
  a28=sqrt(a28);
  a08=(a08/a28);
  a06=(a00*a08);
  a04=(a04/a28);
  a30=(a16*a04);
  a06=(a06+a30);
  a30=(a18*a06);
  a31=(a20*a04);
  a29=(a29/a28);
  a28=(a00*a29);
  a31=(a31+a28);
  a28=(a01*a31);
  a30=(a30-a28);
  a28=(a16*a29);
  a32=(a20*a08);
  a28=(a28-a32);
  a32=(a23*a28);
  a30=(a30+a32);
  a13=(a13-a30);
  a13=(a02*a13);
  a15=(a15*a13);
  a13=arg[3]? arg[3][12] : 0;
  a30=arg[0]? arg[0][15] : 0;
  a13=(a13*a30);
  a15=(a15+a13);
  a19=(a19-a15);
  if (res[0]!=0) res[0][1]=a19;
  a19=arg[4]? arg[4][1] : 0;
  a19=(a19*a30);
  a15=(a24*a19);
  a07=(a30*a07);
  a15=(a15-a07);
  a07=arg[3]? arg[3][10] : 0;
  a01=(a08*a01);
  a18=(a29*a18);
  a01=(a01+a18);
  a23=(a04*a23);
  a01=(a01-a23);
  a23=arg[0]? arg[0][6] : 0;
  a16=(a23*a16);
  a18=arg[0]? arg[0][9] : 0;
  a20=(a18*a20);
  a16=(a16+a20);
  a20=arg[0]? arg[0][12] : 0;
  a00=(a20*a00);
  a16=(a16+a00);
  a01=(a01-a16);
  a01=(a02*a01);
  a07=(a07*a01);
  a01=arg[3]? arg[3][13] : 0;
  a01=(a01*a14);
  a07=(a07+a01);
  a15=(a15-a07);
  if (res[0]!=0) res[0][2]=a15;
  a30=(a30*a11);
  a14=(a14*a19);
  a30=(a30-a14);
  a14=arg[3]? arg[3][11] : 0;
  a06=(a06*a18);
  a31=(a31*a23);
  a06=(a06-a31);
  a28=(a28*a20);
  a06=(a06+a28);
  a26=(a26*a08);
  a22=(a22*a29);
  a26=(a26+a22);
  a27=(a27*a04);
  a26=(a26-a27);
  a06=(a06-a26);
  a02=(a02*a06);
  a14=(a14*a02);
  a02=arg[3]? arg[3][14] : 0;
  a02=(a02*a24);
  a14=(a14+a02);
  a30=(a30-a14);
  if (res[0]!=0) res[0][3]=a30;
  a30=arg[4]? arg[4][4] : 0;
  a14=arg[3]? arg[3][15] : 0;
  a03=(a03-a10);
  a14=(a14*a03);
  a03=arg[3]? arg[3][16] : 0;
  a17=(a17-a21);
  a03=(a03*a17);
  a14=(a14+a03);
  a30=(a30*a14);
  a30=(a30-a05);
  a14=arg[3]? arg[3][17] : 0;
  a03=arg[5]? arg[5][0] : 0;
  a05=(a05-a03);
  a14=(a14*a05);
  a30=(a30-a14);
  if (res[0]!=0) res[0][4]=a30;
  if (res[1]!=0) res[1][0]=a09;
  if (res[1]!=0) res[1][1]=a25;
  if (res[1]!=0) res[1][2]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int faithful_baseline(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int faithful_baseline_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void faithful_baseline_release(int mem) {
}

CASADI_SYMBOL_EXPORT void faithful_baseline_incref(void) {
}

CASADI_SYMBOL_EXPORT void faithful_baseline_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int faithful_baseline_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int faithful_baseline_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real faithful_baseline_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* faithful_baseline_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x_bar";
    case 1: return "platform";
    case 2: return "yd";
    case 3: return "gains";
    case 4: return "params";
    case 5: return "f_L_hat";
    case 6: return "s_cart";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* faithful_baseline_name_out(casadi_int i) {
  switch (i) {
    case 0: return "u";
    case 1: return "e_cart";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* faithful_baseline_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s4;
    case 6: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* faithful_baseline_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int faithful_baseline_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int faithful_baseline_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


