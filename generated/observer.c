/* GENERATED FILE -- DO NOT EDIT.
 * Generated from derivation/observer.py by `make generate` (python -m derivation.generate).
 * stamp: a45cea630d21b9e9 (sympy 1.14.0, casadi 3.8.2)
 * Functions (inputs -> outputs, dense column vectors, doubles):
 *   attitude(R_C[9], w_34[2], w_5[3], w_7[3], f_R[1], m_R[1], h_W[3]) -> (R_R[9], w_8[1], s1_x_h[1]); 140 arithmetic ops
 *   observer_rhs(z_hat[6], R_hat[9], f_tau[2], platform[33], w_z[3], params[6], hgo[2]) -> (z_hat_dot[6]); 171 arithmetic ops
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) observer__ ## ID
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
CASADI_SYMBOL_EXPORT void observer__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int observer__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int observer__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {9, 1, 1};
static const casadi_int casadi_s1[3] = {2, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {1, 1, 1};
static const casadi_int casadi_s4[3] = {6, 1, 1};
static const casadi_int casadi_s5[3] = {33, 1, 1};

/* attitude:(R_C[9],w_34[2],w_5[3],w_7[3],f_R,m_R,h_W[3])->(R_R[9],w_8,s1_x_h) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19;
  a00=arg[2]? arg[2][0] : 0;
  a01=arg[5]? arg[5][0] : 0;
  a00=(a00*a01);
  a02=casadi_sq(a00);
  a03=arg[2]? arg[2][1] : 0;
  a03=(a03*a01);
  a04=casadi_sq(a03);
  a02=(a02+a04);
  a04=arg[4]? arg[4][0] : 0;
  a05=arg[2]? arg[2][2] : 0;
  a05=(a05*a01);
  a04=(a04-a05);
  a05=casadi_sq(a04);
  a02=(a02+a05);
  a02=sqrt(a02);
  a00=(a00/a02);
  a05=arg[0]? arg[0][0] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a06=cos(a01);
  a05=(a05*a06);
  a07=arg[1]? arg[1][1] : 0;
  a08=cos(a07);
  a05=(a05*a08);
  a09=arg[0]? arg[0][1] : 0;
  a07=sin(a07);
  a09=(a09*a07);
  a05=(a05-a09);
  a09=arg[0]? arg[0][2] : 0;
  a09=(a09*a08);
  a01=sin(a01);
  a09=(a09*a01);
  a05=(a05+a09);
  a09=(a00*a05);
  a03=(a03/a02);
  a10=arg[3]? arg[3][2] : 0;
  a11=(a03*a10);
  a04=(a04/a02);
  a12=arg[3]? arg[3][1] : 0;
  a13=(a04*a12);
  a11=(a11+a13);
  a13=casadi_sq(a11);
  a14=arg[3]? arg[3][0] : 0;
  a15=(a04*a14);
  a10=(a00*a10);
  a15=(a15+a10);
  a10=casadi_sq(a15);
  a13=(a13+a10);
  a14=(a03*a14);
  a12=(a00*a12);
  a14=(a14-a12);
  a12=casadi_sq(a14);
  a13=(a13+a12);
  a13=sqrt(a13);
  a11=(a11/a13);
  a12=arg[6]? arg[6][2] : 0;
  a10=arg[0]? arg[0][3] : 0;
  a10=(a10*a06);
  a10=(a10*a08);
  a16=arg[0]? arg[0][4] : 0;
  a16=(a16*a07);
  a10=(a10-a16);
  a16=arg[0]? arg[0][5] : 0;
  a16=(a16*a08);
  a16=(a16*a01);
  a10=(a10+a16);
  a16=(a12*a10);
  a17=arg[6]? arg[6][1] : 0;
  a18=arg[0]? arg[0][6] : 0;
  a18=(a18*a06);
  a18=(a18*a08);
  a06=arg[0]? arg[0][7] : 0;
  a06=(a06*a07);
  a18=(a18-a06);
  a06=arg[0]? arg[0][8] : 0;
  a06=(a06*a08);
  a06=(a06*a01);
  a18=(a18+a06);
  a06=(a17*a18);
  a16=(a16-a06);
  a06=casadi_sq(a16);
  a01=arg[6]? arg[6][0] : 0;
  a08=(a01*a18);
  a12=(a12*a05);
  a08=(a08-a12);
  a12=casadi_sq(a08);
  a06=(a06+a12);
  a17=(a17*a05);
  a01=(a01*a10);
  a17=(a17-a01);
  a01=casadi_sq(a17);
  a06=(a06+a01);
  a06=sqrt(a06);
  a16=(a16/a06);
  a01=(a11*a16);
  a09=(a09+a01);
  a14=(a14/a13);
  a01=(a03*a14);
  a15=(a15/a13);
  a13=(a04*a15);
  a01=(a01+a13);
  a17=(a17/a06);
  a13=(a10*a17);
  a08=(a08/a06);
  a12=(a18*a08);
  a13=(a13-a12);
  a12=(a01*a13);
  a09=(a09+a12);
  a09=(-a09);
  if (res[0]!=0) res[0][0]=a09;
  a09=(a15*a16);
  a12=(a03*a05);
  a09=(a09-a12);
  a12=(a00*a14);
  a07=(a04*a11);
  a12=(a12-a07);
  a07=(a12*a13);
  a09=(a09+a07);
  if (res[0]!=0) res[0][1]=a09;
  a09=(a04*a05);
  a07=(a14*a16);
  a09=(a09+a07);
  a07=(a00*a15);
  a19=(a03*a11);
  a07=(a07+a19);
  a13=(a07*a13);
  a09=(a09-a13);
  if (res[0]!=0) res[0][2]=a09;
  a09=(a00*a10);
  a13=(a11*a08);
  a09=(a09+a13);
  a13=(a18*a16);
  a19=(a05*a17);
  a13=(a13-a19);
  a19=(a01*a13);
  a09=(a09+a19);
  a09=(-a09);
  if (res[0]!=0) res[0][3]=a09;
  a09=(a15*a08);
  a19=(a03*a10);
  a09=(a09-a19);
  a19=(a12*a13);
  a09=(a09+a19);
  if (res[0]!=0) res[0][4]=a09;
  a09=(a04*a10);
  a19=(a14*a08);
  a09=(a09+a19);
  a13=(a07*a13);
  a09=(a09-a13);
  if (res[0]!=0) res[0][5]=a09;
  a00=(a00*a18);
  a11=(a11*a17);
  a00=(a00+a11);
  a05=(a05*a08);
  a10=(a10*a16);
  a05=(a05-a10);
  a01=(a01*a05);
  a00=(a00+a01);
  a00=(-a00);
  if (res[0]!=0) res[0][6]=a00;
  a15=(a15*a17);
  a03=(a03*a18);
  a15=(a15-a03);
  a12=(a12*a05);
  a15=(a15+a12);
  if (res[0]!=0) res[0][7]=a15;
  a04=(a04*a18);
  a14=(a14*a17);
  a04=(a04+a14);
  a07=(a07*a05);
  a04=(a04-a07);
  if (res[0]!=0) res[0][8]=a04;
  if (res[1]!=0) res[1][0]=a02;
  if (res[2]!=0) res[2][0]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int attitude(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int attitude_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void attitude_release(int mem) {
}

CASADI_SYMBOL_EXPORT void attitude_incref(void) {
}

CASADI_SYMBOL_EXPORT void attitude_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int attitude_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int attitude_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real attitude_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* attitude_name_in(casadi_int i) {
  switch (i) {
    case 0: return "R_C";
    case 1: return "w_34";
    case 2: return "w_5";
    case 3: return "w_7";
    case 4: return "f_R";
    case 5: return "m_R";
    case 6: return "h_W";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* attitude_name_out(casadi_int i) {
  switch (i) {
    case 0: return "R_R";
    case 1: return "w_8";
    case 2: return "s1_x_h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* attitude_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s2;
    case 4: return casadi_s3;
    case 5: return casadi_s3;
    case 6: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* attitude_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int attitude_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int attitude_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* observer_rhs:(z_hat[6],R_hat[9],f_tau[2],platform[33],w_z[3],params[6],hgo[2])->(z_hat_dot[6]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41;
  a00=arg[0]? arg[0][1] : 0;
  a01=arg[6]? arg[6][0] : 0;
  a02=arg[4]? arg[4][0] : 0;
  a03=arg[0]? arg[0][0] : 0;
  a02=(a02-a03);
  a04=(a01*a02);
  a04=(a00+a04);
  if (res[0]!=0) res[0][0]=a04;
  a04=arg[2]? arg[2][0] : 0;
  a05=arg[3]? arg[3][0] : 0;
  a06=arg[1]? arg[1][2] : 0;
  a05=(a05*a06);
  a07=arg[3]? arg[3][3] : 0;
  a08=arg[1]? arg[1][5] : 0;
  a07=(a07*a08);
  a05=(a05+a07);
  a07=arg[3]? arg[3][6] : 0;
  a09=arg[1]? arg[1][8] : 0;
  a10=(a07*a09);
  a05=(a05+a10);
  a05=(a04*a05);
  a10=arg[0]? arg[0][5] : 0;
  a11=(2.*a10);
  a12=arg[0]? arg[0][3] : 0;
  a11=(a11*a12);
  a13=arg[0]? arg[0][4] : 0;
  a14=sin(a13);
  a11=(a11*a14);
  a15=arg[0]? arg[0][2] : 0;
  a16=sin(a15);
  a11=(a11*a16);
  a17=cos(a13);
  a18=cos(a15);
  a19=(a17*a18);
  a20=casadi_sq(a10);
  a21=(a19*a20);
  a22=casadi_sq(a12);
  a23=(a19*a22);
  a21=(a21+a23);
  a11=(a11-a21);
  a11=(a03*a11);
  a21=(2.*a00);
  a23=(a18*a14);
  a24=(a23*a10);
  a25=(a17*a16);
  a26=(a25*a12);
  a24=(a24+a26);
  a26=(a21*a24);
  a11=(a11-a26);
  a26=arg[3]? arg[3][12] : 0;
  a11=(a11+a26);
  a26=(a25*a03);
  a27=arg[3]? arg[3][25] : 0;
  a28=(a26*a27);
  a11=(a11+a28);
  a28=arg[3]? arg[3][22] : 0;
  a29=arg[3]? arg[3][11] : 0;
  a30=(a25*a00);
  a31=(a19*a12);
  a16=(a14*a16);
  a32=(a16*a10);
  a31=(a31-a32);
  a32=(a31*a03);
  a30=(a30+a32);
  a30=(2.*a30);
  a29=(a29+a30);
  a30=(a14*a03);
  a32=arg[3]? arg[3][21] : 0;
  a33=(a30*a32);
  a29=(a29-a33);
  a33=(a19*a03);
  a34=(a33*a28);
  a29=(a29-a34);
  a34=(a28*a29);
  a11=(a11+a34);
  a34=arg[3]? arg[3][26] : 0;
  a35=(a30*a34);
  a11=(a11+a35);
  a35=arg[3]? arg[3][23] : 0;
  a36=arg[3]? arg[3][10] : 0;
  a37=(a14*a00);
  a38=(a17*a10);
  a39=(a38*a03);
  a37=(a37+a39);
  a37=(-a37);
  a37=(2.*a37);
  a36=(a36+a37);
  a37=(a33*a35);
  a36=(a36+a37);
  a37=(a26*a32);
  a36=(a36-a37);
  a37=(a35*a36);
  a11=(a11-a37);
  a37=arg[5]? arg[5][0] : 0;
  a11=(a11*a37);
  a05=(a05-a11);
  a11=arg[5]? arg[5][5] : 0;
  a07=(a07*a11);
  a07=(a07*a37);
  a05=(a05-a07);
  a07=(a05*a19);
  a39=arg[3]? arg[3][1] : 0;
  a39=(a39*a06);
  a40=arg[3]? arg[3][4] : 0;
  a40=(a40*a08);
  a39=(a39+a40);
  a40=arg[3]? arg[3][7] : 0;
  a41=(a40*a09);
  a39=(a39+a41);
  a39=(a04*a39);
  a41=(a30*a20);
  a38=(a21*a38);
  a41=(a41-a38);
  a38=arg[3]? arg[3][13] : 0;
  a41=(a41+a38);
  a34=(a33*a34);
  a41=(a41+a34);
  a34=arg[3]? arg[3][9] : 0;
  a00=(a19*a00);
  a24=(a24*a03);
  a00=(a00-a24);
  a00=(2.*a00);
  a34=(a34+a00);
  a00=(a26*a28);
  a34=(a34+a00);
  a00=(a30*a35);
  a34=(a34+a00);
  a35=(a35*a34);
  a41=(a41+a35);
  a35=arg[3]? arg[3][24] : 0;
  a26=(a26*a35);
  a41=(a41-a26);
  a29=(a32*a29);
  a41=(a41-a29);
  a41=(a41*a37);
  a39=(a39-a41);
  a40=(a40*a11);
  a40=(a40*a37);
  a39=(a39-a40);
  a40=(a39*a14);
  a07=(a07-a40);
  a40=arg[3]? arg[3][2] : 0;
  a40=(a40*a06);
  a06=arg[3]? arg[3][5] : 0;
  a06=(a06*a08);
  a40=(a40+a06);
  a06=arg[3]? arg[3][8] : 0;
  a09=(a06*a09);
  a40=(a40+a09);
  a04=(a04*a40);
  a40=-2.;
  a40=(a40*a18);
  a40=(a40*a10);
  a40=(a40*a12);
  a40=(a40*a14);
  a20=(a25*a20);
  a22=(a25*a22);
  a20=(a20+a22);
  a40=(a40-a20);
  a40=(a03*a40);
  a21=(a21*a31);
  a40=(a40+a21);
  a21=arg[3]? arg[3][14] : 0;
  a40=(a40+a21);
  a30=(a30*a35);
  a40=(a40-a30);
  a32=(a32*a36);
  a40=(a40+a32);
  a33=(a33*a27);
  a40=(a40-a33);
  a28=(a28*a34);
  a40=(a40-a28);
  a40=(a40*a37);
  a04=(a04-a40);
  a06=(a06*a11);
  a06=(a06*a37);
  a04=(a04-a06);
  a06=(a04*a25);
  a07=(a07+a06);
  a06=arg[2]? arg[2][1] : 0;
  a07=(a07+a06);
  a06=arg[5]? arg[5][4] : 0;
  a06=(a06+a37);
  a07=(a07/a06);
  a06=arg[6]? arg[6][1] : 0;
  a02=(a06*a02);
  a07=(a07+a02);
  if (res[0]!=0) res[0][1]=a07;
  a07=arg[4]? arg[4][1] : 0;
  a07=(a07-a15);
  a15=(a01*a07);
  a12=(a12+a15);
  if (res[0]!=0) res[0][2]=a12;
  a03=(1./a03);
  a03=(a03/a37);
  a37=casadi_sq(a17);
  a37=(a03/a37);
  a19=(a04*a19);
  a25=(a05*a25);
  a19=(a19-a25);
  a37=(a37*a19);
  a07=(a06*a07);
  a37=(a37+a07);
  if (res[0]!=0) res[0][3]=a37;
  a37=arg[4]? arg[4][2] : 0;
  a37=(a37-a13);
  a01=(a01*a37);
  a10=(a10+a01);
  if (res[0]!=0) res[0][4]=a10;
  a06=(a06*a37);
  a05=(a05*a23);
  a39=(a39*a17);
  a05=(a05+a39);
  a04=(a04*a16);
  a05=(a05+a04);
  a03=(a03*a05);
  a06=(a06-a03);
  if (res[0]!=0) res[0][5]=a06;
  return 0;
}

CASADI_SYMBOL_EXPORT int observer_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int observer_rhs_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void observer_rhs_release(int mem) {
}

CASADI_SYMBOL_EXPORT void observer_rhs_incref(void) {
}

CASADI_SYMBOL_EXPORT void observer_rhs_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int observer_rhs_n_in(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_int observer_rhs_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real observer_rhs_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* observer_rhs_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z_hat";
    case 1: return "R_hat";
    case 2: return "f_tau";
    case 3: return "platform";
    case 4: return "w_z";
    case 5: return "params";
    case 6: return "hgo";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* observer_rhs_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_hat_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* observer_rhs_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s5;
    case 4: return casadi_s2;
    case 5: return casadi_s4;
    case 6: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* observer_rhs_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int observer_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int observer_rhs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 7*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


