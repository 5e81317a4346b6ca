/* GENERATED FILE -- DO NOT EDIT.
 * Generated from derivation/extensions.py by `make generate` (python -m derivation.generate).
 * stamp: a45cea630d21b9e9 (sympy 1.14.0, casadi 3.8.2)
 * Functions (inputs -> outputs, dense column vectors, doubles):
 *   winch_observer(z_winch[3], w_2[1], tau_W_bar[1], J_W_bar[1], omega[1]) -> (z_winch_dot[3]); 13 arithmetic ops
 *   mass_from_tension(f_R[1], w_5[3], f_L_hat[1], m_fallback[1]) -> (m_star[1]); 21 arithmetic ops
 *   torque_observer(w_hat[3], tau_d[3], gyro[3], tau_R[3], J_R[3], omega[1]) -> (w_hat_dot[3], tau_d_dot[3]); 38 arithmetic ops
 *   platform_observer(z_platform[27], accel[3], gyro_C[3], R_C[9], v_C[3], w_C[3], g[1], omega[1], chains[1]) -> (z_platform_dot[27], v_C_dot[3]); 180 arithmetic ops
 *   cartesian_integral(q[3], q_d[3], s_cart[3]) -> (e_cart[3], s_q[3]); 41 arithmetic ops
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) extensions__ ## ID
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
#define casadi_f2 CASADI_PREFIX(f2)
#define casadi_f3 CASADI_PREFIX(f3)
#define casadi_f4 CASADI_PREFIX(f4)
#define casadi_fmax CASADI_PREFIX(fmax)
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

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void extensions__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int extensions__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int extensions__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {3, 1, 1};
static const casadi_int casadi_s1[3] = {1, 1, 1};
static const casadi_int casadi_s2[3] = {27, 1, 1};
static const casadi_int casadi_s3[3] = {9, 1, 1};

/* winch_observer:(z_winch[3],w_2,tau_W_bar,J_W_bar,omega)->(z_winch_dot[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[0]? arg[0][1] : 0;
  a1=3.;
  a2=arg[4]? arg[4][0] : 0;
  a3=(a1*a2);
  a4=arg[1]? arg[1][0] : 0;
  a5=arg[0]? arg[0][0] : 0;
  a4=(a4-a5);
  a3=(a3*a4);
  a0=(a0+a3);
  if (res[0]!=0) res[0][0]=a0;
  a0=arg[2]? arg[2][0] : 0;
  a3=arg[0]? arg[0][2] : 0;
  a0=(a0+a3);
  a3=arg[3]? arg[3][0] : 0;
  a0=(a0/a3);
  a5=casadi_sq(a2);
  a1=(a1*a5);
  a1=(a1*a4);
  a0=(a0+a1);
  if (res[0]!=0) res[0][1]=a0;
  a2=(a2*a5);
  a3=(a3*a2);
  a3=(a3*a4);
  if (res[0]!=0) res[0][2]=a3;
  return 0;
}

CASADI_SYMBOL_EXPORT int winch_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int winch_observer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void winch_observer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void winch_observer_incref(void) {
}

CASADI_SYMBOL_EXPORT void winch_observer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int winch_observer_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int winch_observer_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real winch_observer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* winch_observer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z_winch";
    case 1: return "w_2";
    case 2: return "tau_W_bar";
    case 3: return "J_W_bar";
    case 4: return "omega";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* winch_observer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_winch_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* winch_observer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    case 4: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* winch_observer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int winch_observer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int winch_observer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* mass_from_tension:(f_R,w_5[3],f_L_hat,m_fallback)->(m_star) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7;
  a0=1.0000000000000000e-03;
  a1=arg[2]? arg[2][0] : 0;
  a0=(a0<a1);
  a2=arg[0]? arg[0][0] : 0;
  a3=arg[1]? arg[1][2] : 0;
  a4=(a2*a3);
  a5=casadi_sq(a4);
  a6=arg[1]? arg[1][0] : 0;
  a6=casadi_sq(a6);
  a7=arg[1]? arg[1][1] : 0;
  a7=casadi_sq(a7);
  a6=(a6+a7);
  a3=casadi_sq(a3);
  a6=(a6+a3);
  a2=casadi_sq(a2);
  a1=casadi_sq(a1);
  a2=(a2-a1);
  a2=(a6*a2);
  a5=(a5-a2);
  a2=0.;
  a5=casadi_fmax(a5,a2);
  a5=sqrt(a5);
  a4=(a4-a5);
  a4=(a4/a6);
  a4=(a0?a4:0);
  a0=(!a0);
  a6=arg[3]? arg[3][0] : 0;
  a0=(a0?a6:0);
  a4=(a4+a0);
  if (res[0]!=0) res[0][0]=a4;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_from_tension(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int mass_from_tension_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void mass_from_tension_release(int mem) {
}

CASADI_SYMBOL_EXPORT void mass_from_tension_incref(void) {
}

CASADI_SYMBOL_EXPORT void mass_from_tension_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int mass_from_tension_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int mass_from_tension_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real mass_from_tension_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_from_tension_name_in(casadi_int i) {
  switch (i) {
    case 0: return "f_R";
    case 1: return "w_5";
    case 2: return "f_L_hat";
    case 3: return "m_fallback";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* mass_from_tension_name_out(casadi_int i) {
  switch (i) {
    case 0: return "m_star";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_from_tension_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* mass_from_tension_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int mass_from_tension_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int mass_from_tension_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* torque_observer:(w_hat[3],tau_d[3],gyro[3],tau_R[3],J_R[3],omega)->(w_hat_dot[3],tau_d_dot[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13;
  a00=arg[3]? arg[3][0] : 0;
  a01=arg[2]? arg[2][1] : 0;
  a02=arg[4]? arg[4][2] : 0;
  a03=arg[2]? arg[2][2] : 0;
  a04=(a02*a03);
  a05=(a01*a04);
  a06=arg[4]? arg[4][1] : 0;
  a07=(a06*a01);
  a08=(a03*a07);
  a05=(a05-a08);
  a00=(a00-a05);
  a05=arg[1]? arg[1][0] : 0;
  a00=(a00+a05);
  a05=arg[4]? arg[4][0] : 0;
  a00=(a00/a05);
  a08=arg[5]? arg[5][0] : 0;
  a09=(2.*a08);
  a10=arg[2]? arg[2][0] : 0;
  a11=arg[0]? arg[0][0] : 0;
  a11=(a10-a11);
  a12=(a09*a11);
  a00=(a00+a12);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[3]? arg[3][1] : 0;
  a12=(a05*a10);
  a13=(a03*a12);
  a04=(a10*a04);
  a13=(a13-a04);
  a00=(a00-a13);
  a13=arg[1]? arg[1][1] : 0;
  a00=(a00+a13);
  a00=(a00/a06);
  a13=arg[0]? arg[0][1] : 0;
  a13=(a01-a13);
  a04=(a09*a13);
  a00=(a00+a04);
  if (res[0]!=0) res[0][1]=a00;
  a00=arg[3]? arg[3][2] : 0;
  a10=(a10*a07);
  a01=(a01*a12);
  a10=(a10-a01);
  a00=(a00-a10);
  a10=arg[1]? arg[1][2] : 0;
  a00=(a00+a10);
  a00=(a00/a02);
  a10=arg[0]? arg[0][2] : 0;
  a03=(a03-a10);
  a09=(a09*a03);
  a00=(a00+a09);
  if (res[0]!=0) res[0][2]=a00;
  a08=casadi_sq(a08);
  a05=(a05*a08);
  a05=(a05*a11);
  if (res[1]!=0) res[1][0]=a05;
  a06=(a06*a08);
  a06=(a06*a13);
  if (res[1]!=0) res[1][1]=a06;
  a02=(a02*a08);
  a02=(a02*a03);
  if (res[1]!=0) res[1][2]=a02;
  return 0;
}

CASADI_SYMBOL_EXPORT int torque_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int torque_observer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void torque_observer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void torque_observer_incref(void) {
}

CASADI_SYMBOL_EXPORT void torque_observer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int torque_observer_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int torque_observer_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real torque_observer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* torque_observer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "w_hat";
    case 1: return "tau_d";
    case 2: return "gyro";
    case 3: return "tau_R";
    case 4: return "J_R";
    case 5: return "omega";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* torque_observer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "w_hat_dot";
    case 1: return "tau_d_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* torque_observer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s0;
    case 4: return casadi_s0;
    case 5: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* torque_observer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int torque_observer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int torque_observer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_observer:(z_platform[27],accel[3],gyro_C[3],R_C[9],v_C[3],w_C[3],g,omega,chains)->(z_platform_dot[27],v_C_dot[3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20;
  a00=0.;
  a01=arg[8]? arg[8][0] : 0;
  a00=(a00<a01);
  a01=arg[0]? arg[0][3] : 0;
  a02=4.;
  a03=arg[7]? arg[7][0] : 0;
  a04=(a02*a03);
  a05=arg[1]? arg[1][0] : 0;
  a06=arg[6]? arg[6][0] : 0;
  a07=arg[3]? arg[3][6] : 0;
  a07=(a06*a07);
  a05=(a05-a07);
  a07=arg[5]? arg[5][1] : 0;
  a08=arg[4]? arg[4][2] : 0;
  a09=(a07*a08);
  a10=arg[5]? arg[5][2] : 0;
  a11=arg[4]? arg[4][1] : 0;
  a12=(a10*a11);
  a09=(a09-a12);
  a05=(a05-a09);
  a09=arg[0]? arg[0][0] : 0;
  a09=(a05-a09);
  a12=(a04*a09);
  a12=(a01+a12);
  a12=(a00?a12:0);
  a13=(!a00);
  a14=3.;
  a15=(a14*a03);
  a16=(a15*a09);
  a01=(a01+a16);
  a01=(a13?a01:0);
  a12=(a12+a01);
  if (res[0]!=0) res[0][0]=a12;
  a12=arg[0]? arg[0][4] : 0;
  a01=arg[1]? arg[1][1] : 0;
  a16=arg[3]? arg[3][7] : 0;
  a16=(a06*a16);
  a01=(a01-a16);
  a16=arg[4]? arg[4][0] : 0;
  a10=(a10*a16);
  a17=arg[5]? arg[5][0] : 0;
  a08=(a17*a08);
  a10=(a10-a08);
  a01=(a01-a10);
  a10=arg[0]? arg[0][1] : 0;
  a10=(a01-a10);
  a08=(a04*a10);
  a08=(a12+a08);
  a08=(a00?a08:0);
  a18=(a15*a10);
  a12=(a12+a18);
  a12=(a13?a12:0);
  a08=(a08+a12);
  if (res[0]!=0) res[0][1]=a08;
  a08=arg[0]? arg[0][5] : 0;
  a12=arg[1]? arg[1][2] : 0;
  a18=arg[3]? arg[3][8] : 0;
  a06=(a06*a18);
  a12=(a12-a06);
  a17=(a17*a11);
  a07=(a07*a16);
  a17=(a17-a07);
  a12=(a12-a17);
  a17=arg[0]? arg[0][2] : 0;
  a17=(a12-a17);
  a04=(a04*a17);
  a04=(a08+a04);
  a04=(a00?a04:0);
  a07=(a15*a17);
  a08=(a08+a07);
  a08=(a13?a08:0);
  a04=(a04+a08);
  if (res[0]!=0) res[0][2]=a04;
  a04=arg[0]? arg[0][6] : 0;
  a08=6.;
  a07=casadi_sq(a03);
  a08=(a08*a07);
  a16=(a08*a09);
  a16=(a04+a16);
  a16=(a00?a16:0);
  a14=(a14*a07);
  a11=(a14*a09);
  a04=(a04+a11);
  a04=(a13?a04:0);
  a16=(a16+a04);
  if (res[0]!=0) res[0][3]=a16;
  a16=arg[0]? arg[0][7] : 0;
  a04=(a08*a10);
  a04=(a16+a04);
  a04=(a00?a04:0);
  a11=(a14*a10);
  a16=(a16+a11);
  a16=(a13?a16:0);
  a04=(a04+a16);
  if (res[0]!=0) res[0][4]=a04;
  a04=arg[0]? arg[0][8] : 0;
  a08=(a08*a17);
  a08=(a04+a08);
  a08=(a00?a08:0);
  a16=(a14*a17);
  a04=(a04+a16);
  a04=(a13?a04:0);
  a08=(a08+a04);
  if (res[0]!=0) res[0][5]=a08;
  a08=arg[0]? arg[0][18] : 0;
  a04=(a03*a07);
  a02=(a02*a04);
  a16=(a02*a09);
  a08=(a08+a16);
  a08=(a00?a08:0);
  a16=(a04*a09);
  a16=(a13?a16:0);
  a08=(a08+a16);
  if (res[0]!=0) res[0][6]=a08;
  a08=arg[0]? arg[0][19] : 0;
  a16=(a02*a10);
  a08=(a08+a16);
  a08=(a00?a08:0);
  a16=(a04*a10);
  a16=(a13?a16:0);
  a08=(a08+a16);
  if (res[0]!=0) res[0][7]=a08;
  a08=arg[0]? arg[0][20] : 0;
  a02=(a02*a17);
  a08=(a08+a02);
  a08=(a00?a08:0);
  a02=(a04*a17);
  a02=(a13?a02:0);
  a08=(a08+a02);
  if (res[0]!=0) res[0][8]=a08;
  a08=arg[0]? arg[0][12] : 0;
  a02=5.;
  a16=(a02*a03);
  a11=arg[2]? arg[2][0] : 0;
  a06=arg[0]? arg[0][9] : 0;
  a11=(a11-a06);
  a06=(a16*a11);
  a06=(a08+a06);
  a06=(a00?a06:0);
  a18=(a15*a11);
  a08=(a08+a18);
  a08=(a13?a08:0);
  a06=(a06+a08);
  if (res[0]!=0) res[0][9]=a06;
  a06=arg[0]? arg[0][13] : 0;
  a08=arg[2]? arg[2][1] : 0;
  a18=arg[0]? arg[0][10] : 0;
  a08=(a08-a18);
  a18=(a16*a08);
  a18=(a06+a18);
  a18=(a00?a18:0);
  a19=(a15*a08);
  a06=(a06+a19);
  a06=(a13?a06:0);
  a18=(a18+a06);
  if (res[0]!=0) res[0][10]=a18;
  a18=arg[0]? arg[0][14] : 0;
  a06=arg[2]? arg[2][2] : 0;
  a19=arg[0]? arg[0][11] : 0;
  a06=(a06-a19);
  a16=(a16*a06);
  a16=(a18+a16);
  a16=(a00?a16:0);
  a15=(a15*a06);
  a18=(a18+a15);
  a18=(a13?a18:0);
  a16=(a16+a18);
  if (res[0]!=0) res[0][11]=a16;
  a16=arg[0]? arg[0][15] : 0;
  a18=10.;
  a15=(a18*a07);
  a19=(a15*a11);
  a19=(a16+a19);
  a19=(a00?a19:0);
  a20=(a14*a11);
  a16=(a16+a20);
  a16=(a13?a16:0);
  a19=(a19+a16);
  if (res[0]!=0) res[0][12]=a19;
  a19=arg[0]? arg[0][16] : 0;
  a16=(a15*a08);
  a16=(a19+a16);
  a16=(a00?a16:0);
  a20=(a14*a08);
  a19=(a19+a20);
  a19=(a13?a19:0);
  a16=(a16+a19);
  if (res[0]!=0) res[0][13]=a16;
  a16=arg[0]? arg[0][17] : 0;
  a15=(a15*a06);
  a15=(a16+a15);
  a15=(a00?a15:0);
  a14=(a14*a06);
  a16=(a16+a14);
  a16=(a13?a16:0);
  a15=(a15+a16);
  if (res[0]!=0) res[0][14]=a15;
  a15=arg[0]? arg[0][21] : 0;
  a18=(a18*a04);
  a16=(a18*a11);
  a15=(a15+a16);
  a15=(a00?a15:0);
  a16=(a04*a11);
  a16=(a13?a16:0);
  a15=(a15+a16);
  if (res[0]!=0) res[0][15]=a15;
  a15=arg[0]? arg[0][22] : 0;
  a16=(a18*a08);
  a15=(a15+a16);
  a15=(a00?a15:0);
  a16=(a04*a08);
  a16=(a13?a16:0);
  a15=(a15+a16);
  if (res[0]!=0) res[0][16]=a15;
  a15=arg[0]? arg[0][23] : 0;
  a18=(a18*a06);
  a15=(a15+a18);
  a15=(a00?a15:0);
  a04=(a04*a06);
  a13=(a13?a04:0);
  a15=(a15+a13);
  if (res[0]!=0) res[0][17]=a15;
  a07=casadi_sq(a07);
  a09=(a07*a09);
  a09=(a00?a09:0);
  if (res[0]!=0) res[0][18]=a09;
  a10=(a07*a10);
  a10=(a00?a10:0);
  if (res[0]!=0) res[0][19]=a10;
  a17=(a07*a17);
  a17=(a00?a17:0);
  if (res[0]!=0) res[0][20]=a17;
  a17=arg[0]? arg[0][24] : 0;
  a02=(a02*a07);
  a10=(a02*a11);
  a17=(a17+a10);
  a17=(a00?a17:0);
  if (res[0]!=0) res[0][21]=a17;
  a17=arg[0]? arg[0][25] : 0;
  a10=(a02*a08);
  a17=(a17+a10);
  a17=(a00?a17:0);
  if (res[0]!=0) res[0][22]=a17;
  a17=arg[0]? arg[0][26] : 0;
  a02=(a02*a06);
  a17=(a17+a02);
  a17=(a00?a17:0);
  if (res[0]!=0) res[0][23]=a17;
  a03=(a03*a07);
  a11=(a03*a11);
  a11=(a00?a11:0);
  if (res[0]!=0) res[0][24]=a11;
  a08=(a03*a08);
  a08=(a00?a08:0);
  if (res[0]!=0) res[0][25]=a08;
  a03=(a03*a06);
  a00=(a00?a03:0);
  if (res[0]!=0) res[0][26]=a00;
  if (res[1]!=0) res[1][0]=a05;
  if (res[1]!=0) res[1][1]=a01;
  if (res[1]!=0) res[1][2]=a12;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_observer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_observer_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_observer_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_observer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_observer_n_in(void) { return 9;}

CASADI_SYMBOL_EXPORT casadi_int platform_observer_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real platform_observer_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_observer_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z_platform";
    case 1: return "accel";
    case 2: return "gyro_C";
    case 3: return "R_C";
    case 4: return "v_C";
    case 5: return "w_C";
    case 6: return "g";
    case 7: return "omega";
    case 8: return "chains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_observer_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_platform_dot";
    case 1: return "v_C_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_observer_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    case 3: return casadi_s3;
    case 4: return casadi_s0;
    case 5: return casadi_s0;
    case 6: return casadi_s1;
    case 7: return casadi_s1;
    case 8: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_observer_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_observer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_observer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 9*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* cartesian_integral:(q[3],q_d[3],s_cart[3])->(e_cart[3],s_q[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  a00=arg[1]? arg[1][0] : 0;
  a01=arg[1]? arg[1][2] : 0;
  a02=cos(a01);
  a03=arg[1]? arg[1][1] : 0;
  a04=cos(a03);
  a04=(a02*a04);
  a04=(a00*a04);
  a05=arg[0]? arg[0][0] : 0;
  a06=arg[0]? arg[0][2] : 0;
  a07=cos(a06);
  a08=arg[0]? arg[0][1] : 0;
  a09=cos(a08);
  a10=(a07*a09);
  a11=(a05*a10);
  a04=(a04-a11);
  if (res[0]!=0) res[0][0]=a04;
  a06=sin(a06);
  a04=(a05*a06);
  a01=sin(a01);
  a01=(a00*a01);
  a04=(a04-a01);
  if (res[0]!=0) res[0][1]=a04;
  a03=sin(a03);
  a02=(a02*a03);
  a00=(a00*a02);
  a08=sin(a08);
  a02=(a07*a08);
  a03=(a05*a02);
  a00=(a00-a03);
  if (res[0]!=0) res[0][2]=a00;
  a00=arg[2]? arg[2][0] : 0;
  a03=(a10*a00);
  a04=arg[2]? arg[2][1] : 0;
  a01=(a06*a04);
  a03=(a03-a01);
  a01=arg[2]? arg[2][2] : 0;
  a11=(a02*a01);
  a03=(a03+a11);
  if (res[1]!=0) res[1][0]=a03;
  a10=(a10*a01);
  a02=(a02*a00);
  a10=(a10-a02);
  a02=casadi_sq(a07);
  a02=(a05*a02);
  a10=(a10/a02);
  if (res[1]!=0) res[1][1]=a10;
  a09=(a06*a09);
  a09=(a09*a00);
  a07=(a07*a04);
  a09=(a09+a07);
  a06=(a06*a08);
  a06=(a06*a01);
  a09=(a09+a06);
  a09=(a09/a05);
  a09=(-a09);
  if (res[1]!=0) res[1][2]=a09;
  return 0;
}

CASADI_SYMBOL_EXPORT int cartesian_integral(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int cartesian_integral_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void cartesian_integral_release(int mem) {
}

CASADI_SYMBOL_EXPORT void cartesian_integral_incref(void) {
}

CASADI_SYMBOL_EXPORT void cartesian_integral_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int cartesian_integral_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int cartesian_integral_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real cartesian_integral_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* cartesian_integral_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "q_d";
    case 2: return "s_cart";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* cartesian_integral_name_out(casadi_int i) {
  switch (i) {
    case 0: return "e_cart";
    case 1: return "s_q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* cartesian_integral_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* cartesian_integral_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int cartesian_integral_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int cartesian_integral_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


