/* GENERATED FILE -- DO NOT EDIT.
 * Generated from derivation/exo.py by `make generate` (python -m derivation.generate).
 * stamp: a45cea630d21b9e9 (sympy 1.14.0, casadi 3.8.2)
 * Functions (inputs -> outputs, dense column vectors, doubles):
 *   platform_road(t[1], platform_road[14]) -> (platform[33], p_C[3], p_C_dot[3], p_C_ddot[3], R_C[9], w_C[3], yd_psi[3]); 1343 arithmetic ops
 *   platform_line(t[1], platform_line[6]) -> (platform[33], p_C[3], p_C_dot[3], p_C_ddot[3], R_C[9], w_C[3], yd_psi[3]); 10 arithmetic ops
 *   platform_ship(t[1], platform_ship[11]) -> (platform[33], p_C[3], p_C_dot[3], p_C_ddot[3], R_C[9], w_C[3], yd_psi[3]); 399 arithmetic ops
 *   platform_hover(t[1], platform_hover[5]) -> (platform[33], p_C[3], p_C_dot[3], p_C_ddot[3], R_C[9], w_C[3], yd_psi[3]); 285 arithmetic ops
 *   platform_road_position(t[1], platform_road[14]) -> (p_C[3], p_C_dot[3], p_C_ddot[3]); 46 arithmetic ops
 *   platform_line_position(t[1], platform_line[6]) -> (p_C[3], p_C_dot[3], p_C_ddot[3]); 2 arithmetic ops
 *   platform_ship_position(t[1], platform_ship[11]) -> (p_C[3], p_C_dot[3], p_C_ddot[3]); 14 arithmetic ops
 *   platform_hover_position(t[1], platform_hover[5]) -> (p_C[3], p_C_dot[3], p_C_ddot[3]); 15 arithmetic ops
 *   plan_task(t[1], plan_task[25]) -> (yd_l[5], yd_phi[5], yd_delta[5], yd_f_L[3]); 999 arithmetic ops
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) exo__ ## ID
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
#define casadi_f5 CASADI_PREFIX(f5)
#define casadi_f6 CASADI_PREFIX(f6)
#define casadi_f7 CASADI_PREFIX(f7)
#define casadi_f8 CASADI_PREFIX(f8)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_s7 CASADI_PREFIX(s7)
#define casadi_s8 CASADI_PREFIX(s8)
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

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void exo__casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int exo__casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int exo__casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {1, 1, 1};
static const casadi_int casadi_s1[3] = {14, 1, 1};
static const casadi_int casadi_s2[3] = {33, 1, 1};
static const casadi_int casadi_s3[3] = {3, 1, 1};
static const casadi_int casadi_s4[3] = {9, 1, 1};
static const casadi_int casadi_s5[3] = {6, 1, 1};
static const casadi_int casadi_s6[3] = {11, 1, 1};
static const casadi_int casadi_s7[3] = {5, 1, 1};
static const casadi_int casadi_s8[3] = {25, 1, 1};

/* platform_road:(t,platform_road[14])->(platform[33],p_C[3],p_C_dot[3],p_C_ddot[3],R_C[9],w_C[3],yd_psi[3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a000, a001, a002, a003, a004, a005, a006, a007, a008, a009, a010, a011;
  casadi_real a012, a013, a014, a015, a016, a017, a018, a019, a020, a021, a022, a023;
  casadi_real a024, a025, a026, a027, a028, a029, a030, a031, a032, a033, a034, a035;
  casadi_real a036, a037, a038, a039, a040, a041, a042, a043, a044, a045, a046, a047;
  casadi_real a048, a049, a050, a051, a052, a053, a054, a055, a056, a057, a058, a059;
  casadi_real a060, a061, a062, a063, a064, a065, a066, a067, a068, a069, a070, a071;
  casadi_real a072, a073, a074, a075, a076, a077, a078, a079, a080, a081, a082, a083;
  casadi_real a084, a085, a086, a087, a088, a089, a090, a091, a092, a093, a094, a095;
  casadi_real a096, a097, a098, a099, a100, a101, a102, a103, a104, a105, a106, a107;
  casadi_real a108, a109, a110, a111, a112, a113, a114, a115, a116, a117, a118, a119;
  casadi_real a120, a121, a122, a123, a124, a125, a126, a127, a128, a129, a130, a131;
  casadi_real a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  casadi_real a144, a145, a146, a147, a148, a149, a150, a151, a152, a153;
  a000=5.0000000000000000e-01;
  a001=2.;
  a002=arg[1]? arg[1][3] : 0;
  a003=arg[1]? arg[1][0] : 0;
  a004=(a002*a003);
  a005=arg[1]? arg[1][4] : 0;
  a006=arg[1]? arg[1][5] : 0;
  a007=arg[1]? arg[1][6] : 0;
  a008=(a006*a007);
  a009=arg[0]? arg[0][0] : 0;
  a010=(a009*a007);
  a011=cos(a010);
  a008=(a008*a011);
  a012=(a005*a008);
  a012=(a004-a012);
  a013=casadi_sq(a012);
  a014=(a002*a008);
  a003=(a005*a003);
  a014=(a014+a003);
  a015=casadi_sq(a014);
  a013=(a013+a015);
  a015=arg[1]? arg[1][9] : 0;
  a016=arg[1]? arg[1][10] : 0;
  a017=(a015*a016);
  a018=(a009*a016);
  a019=cos(a018);
  a017=(a017*a019);
  a020=arg[1]? arg[1][7] : 0;
  a021=arg[1]? arg[1][8] : 0;
  a022=(a020*a021);
  a023=(a009*a021);
  a024=cos(a023);
  a022=(a022*a024);
  a017=(a017+a022);
  a022=casadi_sq(a017);
  a022=(a013+a022);
  a025=sqrt(a022);
  a025=(a001/a025);
  a026=(a000*a025);
  a013=sqrt(a013);
  a027=(a026*a013);
  a028=1.;
  a029=arg[1]? arg[1][1] : 0;
  a008=(a029*a008);
  a030=casadi_sq(a008);
  a028=(a028+a030);
  a030=sqrt(a028);
  a030=(a001/a030);
  a031=(a000*a030);
  a032=(a005*a008);
  a032=(a002-a032);
  a033=(a031*a032);
  a034=(a027*a033);
  if (res[0]!=0) res[0][0]=a034;
  a035=(a026*a017);
  a036=arg[1]? arg[1][11] : 0;
  a037=arg[1]? arg[1][12] : 0;
  a038=(a009*a037);
  a039=sin(a038);
  a040=(a036*a039);
  a041=sin(a040);
  a042=(a035*a041);
  a043=(a033*a042);
  a040=cos(a040);
  a044=(a002*a008);
  a044=(a005+a044);
  a045=(a031*a044);
  a046=(a040*a045);
  a043=(a043+a046);
  a046=(-a043);
  if (res[0]!=0) res[0][1]=a046;
  a047=(a041*a045);
  a048=(a040*a035);
  a049=(a033*a048);
  a047=(a047-a049);
  if (res[0]!=0) res[0][2]=a047;
  a049=(a027*a045);
  if (res[0]!=0) res[0][3]=a049;
  a050=(a040*a033);
  a051=(a042*a045);
  a050=(a050-a051);
  if (res[0]!=0) res[0][4]=a050;
  a051=(a048*a045);
  a052=(a033*a041);
  a051=(a051+a052);
  a052=(-a051);
  if (res[0]!=0) res[0][5]=a052;
  if (res[0]!=0) res[0][6]=a035;
  a053=(a027*a041);
  if (res[0]!=0) res[0][7]=a053;
  a054=(a027*a040);
  if (res[0]!=0) res[0][8]=a054;
  a055=(a034*a012);
  a056=(a049*a014);
  a055=(a055+a056);
  a056=(a035*a017);
  a055=(a055+a056);
  if (res[0]!=0) res[0][9]=a055;
  a055=(a050*a014);
  a056=(a043*a012);
  a055=(a055-a056);
  a056=(a053*a017);
  a055=(a055+a056);
  if (res[0]!=0) res[0][10]=a055;
  a055=(a047*a012);
  a056=(a051*a014);
  a055=(a055-a056);
  a056=(a054*a017);
  a055=(a055+a056);
  if (res[0]!=0) res[0][11]=a055;
  a055=casadi_sq(a007);
  a056=(a006*a055);
  a010=sin(a010);
  a056=(a056*a010);
  a057=(a005*a056);
  a058=(a034*a057);
  a059=(a031*a008);
  a060=(a029*a056);
  a061=(a059*a060);
  a062=casadi_sq(a031);
  a063=(a061*a062);
  a064=(a063*a032);
  a065=(a031*a005);
  a066=(a065*a060);
  a064=(a064+a066);
  a066=(a027*a064);
  a067=(a001/a013);
  a067=(a000*a067);
  a068=(a012*a057);
  a056=(a002*a056);
  a069=(a014*a056);
  a068=(a068-a069);
  a069=(a067*a068);
  a070=(a026*a069);
  a071=(a013*a069);
  a072=casadi_sq(a016);
  a073=(a015*a072);
  a018=sin(a018);
  a073=(a073*a018);
  a074=casadi_sq(a021);
  a075=(a020*a074);
  a023=sin(a023);
  a075=(a075*a023);
  a073=(a073+a075);
  a075=(a017*a073);
  a071=(a071-a075);
  a075=(a026*a071);
  a076=casadi_sq(a026);
  a077=(a075*a076);
  a078=(a077*a013);
  a070=(a070-a078);
  a079=(a070*a033);
  a066=(a066+a079);
  a079=(a066*a012);
  a058=(a058+a079);
  a079=(a049*a056);
  a058=(a058-a079);
  a079=(a063*a044);
  a080=(a002*a031);
  a081=(a080*a060);
  a079=(a079-a081);
  a081=(a027*a079);
  a082=(a070*a045);
  a081=(a081+a082);
  a082=(a081*a014);
  a058=(a058+a082);
  a082=(a035*a073);
  a058=(a058-a082);
  a082=(a026*a073);
  a083=(a077*a017);
  a082=(a082+a083);
  a084=(a082*a017);
  a058=(a058-a084);
  if (res[0]!=0) res[0][12]=a058;
  a058=(a082*a041);
  a084=(a036*a037);
  a038=cos(a038);
  a084=(a084*a038);
  a085=(a084*a040);
  a086=(a035*a085);
  a058=(a058-a086);
  a086=(a033*a058);
  a087=(a064*a042);
  a086=(a086-a087);
  a087=(a040*a079);
  a086=(a086-a087);
  a087=(a084*a041);
  a088=(a087*a045);
  a086=(a086+a088);
  a088=(a086*a012);
  a089=(a043*a057);
  a088=(a088-a089);
  a089=(a050*a056);
  a088=(a088-a089);
  a089=(a040*a064);
  a090=(a087*a033);
  a089=(a089-a090);
  a090=(a042*a079);
  a089=(a089-a090);
  a090=(a058*a045);
  a089=(a089+a090);
  a090=(a089*a014);
  a088=(a088+a090);
  a090=(a053*a073);
  a088=(a088-a090);
  a090=(a027*a085);
  a091=(a070*a041);
  a092=(a090+a091);
  a093=(a092*a017);
  a088=(a088+a093);
  if (res[0]!=0) res[0][13]=a088;
  a088=(a047*a057);
  a093=(a040*a082);
  a094=(a087*a035);
  a093=(a093+a094);
  a094=(a033*a093);
  a095=(a064*a048);
  a094=(a094-a095);
  a095=(a041*a079);
  a094=(a094+a095);
  a095=(a085*a045);
  a094=(a094+a095);
  a095=(a094*a012);
  a088=(a088+a095);
  a095=(a051*a056);
  a088=(a088+a095);
  a095=(a093*a045);
  a096=(a048*a079);
  a095=(a095-a096);
  a096=(a033*a085);
  a095=(a095-a096);
  a096=(a064*a041);
  a095=(a095-a096);
  a096=(a095*a014);
  a088=(a088+a096);
  a096=(a054*a073);
  a088=(a088-a096);
  a096=(a070*a040);
  a097=(a027*a087);
  a098=(a096-a097);
  a099=(a098*a017);
  a088=(a088+a099);
  if (res[0]!=0) res[0][14]=a088;
  a055=(a055*a007);
  a088=(a006*a055);
  a088=(a088*a011);
  a099=(a005*a088);
  a100=(a034*a099);
  a101=(a029*a088);
  a102=(a065*a101);
  a103=casadi_sq(a060);
  a104=(a031*a103);
  a105=(a059*a101);
  a104=(a104-a105);
  a105=(a063*a008);
  a106=(a105*a060);
  a104=(a104-a106);
  a106=(a104*a062);
  a107=-2.;
  a061=(a107*a061);
  a108=(a061*a031);
  a109=(a108*a063);
  a106=(a106+a109);
  a109=(a106*a032);
  a102=(a102-a109);
  a109=(a107*a063);
  a109=(a109*a005);
  a109=(a109*a060);
  a102=(a102-a109);
  a109=(a027*a102);
  a110=casadi_sq(a057);
  a111=(a067*a110);
  a112=casadi_sq(a056);
  a113=(a067*a112);
  a111=(a111+a113);
  a113=casadi_sq(a067);
  a114=(a069*a113);
  a115=(a114*a068);
  a111=(a111-a115);
  a115=(a012*a099);
  a116=(a115*a067);
  a111=(a111+a116);
  a088=(a002*a088);
  a116=(a014*a088);
  a117=(a116*a067);
  a111=(a111-a117);
  a117=(a026*a111);
  a118=casadi_sq(a069);
  a119=(a026*a118);
  a120=casadi_sq(a073);
  a121=(a026*a120);
  a119=(a119+a121);
  a121=(a077*a071);
  a119=(a119-a121);
  a121=(a027*a111);
  a119=(a119+a121);
  a072=(a072*a016);
  a121=(a015*a072);
  a121=(a121*a019);
  a074=(a074*a021);
  a122=(a020*a074);
  a122=(a122*a024);
  a121=(a121+a122);
  a122=(a035*a121);
  a119=(a119-a122);
  a123=(a119*a076);
  a075=(a107*a075);
  a124=(a075*a026);
  a125=(a124*a077);
  a123=(a123+a125);
  a125=(a123*a013);
  a125=(a117-a125);
  a126=(-a077);
  a126=(2.*a126);
  a126=(a126*a069);
  a125=(a125+a126);
  a126=(a125*a033);
  a109=(a109+a126);
  a126=(2.*a070);
  a127=(a126*a064);
  a109=(a109+a127);
  a127=(a109*a012);
  a100=(a100+a127);
  a127=(a049*a088);
  a100=(a100-a127);
  a127=(a125*a045);
  a128=(a106*a044);
  a129=(a080*a101);
  a128=(a128+a129);
  a129=(2.*a002);
  a129=(a129*a063);
  a129=(a129*a060);
  a128=(a128+a129);
  a129=(a027*a128);
  a127=(a127-a129);
  a129=(a126*a079);
  a127=(a127+a129);
  a129=(a127*a014);
  a100=(a100+a129);
  a100=(a100-a122);
  a122=(a026*a121);
  a129=(a123*a017);
  a129=(a122+a129);
  a130=(a107*a077);
  a130=(a130*a073);
  a129=(a129+a130);
  a130=(a129*a017);
  a100=(a100-a130);
  a130=(2.*a066);
  a130=(a130*a057);
  a100=(a100+a130);
  a130=(2.*a081);
  a130=(a130*a056);
  a100=(a100-a130);
  a130=(-a082);
  a130=(2.*a130);
  a130=(a130*a073);
  a100=(a100-a130);
  if (res[0]!=0) res[0][15]=a100;
  a100=casadi_sq(a037);
  a130=(a036*a100);
  a130=(a130*a039);
  a131=(a130*a040);
  a132=casadi_sq(a084);
  a133=(a132*a041);
  a134=(a131+a133);
  a135=(a035*a134);
  a136=(a129*a041);
  a135=(a135+a136);
  a136=(2.*a082);
  a136=(a136*a085);
  a135=(a135+a136);
  a136=(a033*a135);
  a137=(a102*a042);
  a136=(a136-a137);
  a137=(a040*a128);
  a136=(a136+a137);
  a137=(a130*a041);
  a132=(a132*a040);
  a137=(a137-a132);
  a132=(a137*a045);
  a136=(a136-a132);
  a132=(a107*a087);
  a132=(a132*a079);
  a136=(a136-a132);
  a132=(2.*a064);
  a138=(a132*a058);
  a136=(a136+a138);
  a138=(a136*a012);
  a139=(a043*a099);
  a138=(a138-a139);
  a139=(a050*a088);
  a138=(a138-a139);
  a139=(a040*a102);
  a140=(a137*a033);
  a139=(a139+a140);
  a140=(a042*a128);
  a139=(a139+a140);
  a140=(a135*a045);
  a139=(a139+a140);
  a140=(-a087);
  a140=(2.*a140);
  a141=(a140*a064);
  a139=(a139+a141);
  a141=(2.*a058);
  a141=(a141*a079);
  a139=(a139+a141);
  a141=(a139*a014);
  a138=(a138+a141);
  a141=(a053*a121);
  a138=(a138-a141);
  a141=(a125*a041);
  a142=(a027*a134);
  a143=(a141-a142);
  a144=(a126*a085);
  a143=(a143+a144);
  a144=(a143*a017);
  a138=(a138+a144);
  a144=(2.*a086);
  a144=(a144*a057);
  a138=(a138+a144);
  a144=(2.*a089);
  a144=(a144*a056);
  a138=(a138-a144);
  a144=(2.*a092);
  a144=(a144*a073);
  a138=(a138-a144);
  if (res[0]!=0) res[0][16]=a138;
  a138=(a047*a099);
  a144=(a040*a129);
  a145=(a137*a035);
  a144=(a144-a145);
  a145=(a140*a082);
  a144=(a144+a145);
  a145=(a033*a144);
  a146=(a102*a048);
  a145=(a145-a146);
  a146=(a041*a128);
  a145=(a145-a146);
  a146=(a134*a045);
  a145=(a145-a146);
  a132=(a132*a093);
  a145=(a145+a132);
  a132=(2.*a085);
  a146=(a132*a079);
  a145=(a145+a146);
  a146=(a145*a012);
  a138=(a138+a146);
  a146=(a051*a088);
  a138=(a138+a146);
  a146=(a048*a128);
  a147=(a144*a045);
  a146=(a146+a147);
  a147=(a033*a134);
  a146=(a146+a147);
  a147=(a102*a041);
  a146=(a146-a147);
  a147=(a107*a064);
  a147=(a147*a085);
  a146=(a146+a147);
  a147=(2.*a093);
  a147=(a147*a079);
  a146=(a146+a147);
  a147=(a146*a014);
  a138=(a138+a147);
  a147=(a054*a121);
  a138=(a138-a147);
  a147=(a027*a137);
  a148=(a125*a040);
  a149=(a147+a148);
  a150=(a126*a087);
  a149=(a149-a150);
  a150=(a149*a017);
  a138=(a138+a150);
  a150=(2.*a094);
  a150=(a150*a057);
  a138=(a138+a150);
  a150=(2.*a095);
  a150=(a150*a056);
  a138=(a138-a150);
  a150=(2.*a098);
  a150=(a150*a073);
  a138=(a138-a150);
  if (res[0]!=0) res[0][17]=a138;
  a104=(a107*a104);
  a104=(a104*a031);
  a061=(a061*a063);
  a061=(a104-a061);
  a061=(a063*a061);
  a138=(a008*a101);
  a138=(a103-a138);
  a138=(a063*a138);
  a031=(a031*a101);
  a150=(a063*a060);
  a031=(a031+a150);
  a031=(a060*a031);
  a138=(a138+a031);
  a030=(a030*a060);
  a105=(a105-a030);
  a105=(a101*a105);
  a138=(a138-a105);
  a055=(a055*a007);
  a105=(a006*a055);
  a105=(a105*a010);
  a030=(a029*a105);
  a059=(a059*a030);
  a138=(a138+a059);
  a059=(a106*a008);
  a059=(a059*a060);
  a138=(a138+a059);
  a138=(a138*a062);
  a061=(a061-a138);
  a108=(a108*a106);
  a061=(a061+a108);
  a104=(a104*a063);
  a061=(a061+a104);
  a032=(a061*a032);
  a065=(a065*a030);
  a032=(a032-a065);
  a065=-3.;
  a104=(a065*a063);
  a104=(a104*a005);
  a104=(a104*a101);
  a032=(a032-a104);
  a104=(a065*a106);
  a104=(a104*a005);
  a104=(a104*a060);
  a032=(a032+a104);
  a104=(a027*a032);
  a108=(a099*a067);
  a138=(a057*a114);
  a108=(a108-a138);
  a108=(a057*a108);
  a138=(2.*a057);
  a138=(a138*a067);
  a062=(a012*a114);
  a138=(a138-a062);
  a138=(a099*a138);
  a108=(a108+a138);
  a138=(a056*a114);
  a062=(a088*a067);
  a138=(a138-a062);
  a138=(a056*a138);
  a108=(a108-a138);
  a138=(-a056);
  a062=(2.*a138);
  a062=(a062*a067);
  a059=(a014*a114);
  a062=(a062-a059);
  a062=(a088*a062);
  a108=(a108-a062);
  a062=(a110+a112);
  a062=(a062+a115);
  a062=(a062-a116);
  a062=(a114*a062);
  a108=(a108-a062);
  a062=(a111*a113);
  a116=(a107*a069);
  a115=(a116*a067);
  a059=(a115*a114);
  a062=(a062+a059);
  a059=(a062*a068);
  a108=(a108-a059);
  a059=(a005*a105);
  a031=(a012*a059);
  a150=(a031*a067);
  a108=(a108-a150);
  a105=(a002*a105);
  a150=(a014*a105);
  a151=(a150*a067);
  a108=(a108+a151);
  a151=(a026*a108);
  a119=(a107*a119);
  a119=(a119*a026);
  a075=(a075*a077);
  a075=(a119-a075);
  a075=(a077*a075);
  a152=(a077*a069);
  a117=(a117-a152);
  a117=(a069*a117);
  a152=(a118+a120);
  a153=(a013*a111);
  a152=(a152+a153);
  a153=(a017*a121);
  a152=(a152-a153);
  a152=(a077*a152);
  a071=(a123*a071);
  a152=(a152+a071);
  a117=(a117-a152);
  a152=(a025*a069);
  a152=(a152-a078);
  a152=(a111*a152);
  a117=(a117+a152);
  a152=(a077*a073);
  a152=(a152-a122);
  a152=(a073*a152);
  a117=(a117-a152);
  a025=(a025*a073);
  a083=(a083+a025);
  a083=(a121*a083);
  a117=(a117+a083);
  a083=(a027*a108);
  a117=(a117+a083);
  a072=(a072*a016);
  a083=(a015*a072);
  a083=(a083*a018);
  a074=(a074*a021);
  a025=(a020*a074);
  a025=(a025*a023);
  a083=(a083+a025);
  a025=(a035*a083);
  a117=(a117+a025);
  a117=(a117*a076);
  a075=(a075+a117);
  a124=(a124*a123);
  a075=(a075+a124);
  a119=(a119*a077);
  a075=(a075+a119);
  a119=(a075*a013);
  a151=(a151-a119);
  a119=3.;
  a124=(a119*a077);
  a124=(a124*a111);
  a151=(a151-a124);
  a124=(a119*a123);
  a124=(a124*a069);
  a151=(a151-a124);
  a124=(a151*a033);
  a104=(a104+a124);
  a124=(a119*a070);
  a117=(a124*a102);
  a104=(a104+a117);
  a117=(a119*a125);
  a076=(a117*a064);
  a104=(a104+a076);
  a104=(a104*a012);
  a076=(a034*a059);
  a104=(a104-a076);
  a076=(a049*a105);
  a104=(a104+a076);
  a061=(a061*a044);
  a080=(a080*a030);
  a061=(a061+a080);
  a080=(a119*a002);
  a063=(a080*a063);
  a063=(a063*a101);
  a061=(a061-a063);
  a080=(a080*a106);
  a080=(a080*a060);
  a061=(a061+a080);
  a080=(a027*a061);
  a106=(a151*a045);
  a080=(a080+a106);
  a106=(a124*a128);
  a080=(a080-a106);
  a106=(a117*a079);
  a080=(a080+a106);
  a080=(a080*a014);
  a104=(a104+a080);
  a104=(a104+a025);
  a075=(a075*a017);
  a026=(a026*a083);
  a075=(a075-a026);
  a077=(a065*a077);
  a077=(a077*a121);
  a075=(a075+a077);
  a123=(a065*a123);
  a123=(a123*a073);
  a075=(a075+a123);
  a123=(a075*a017);
  a104=(a104-a123);
  a066=(a119*a066);
  a066=(a066*a099);
  a104=(a104+a066);
  a109=(a119*a109);
  a109=(a109*a057);
  a104=(a104+a109);
  a081=(a119*a081);
  a081=(a081*a088);
  a104=(a104-a081);
  a127=(a119*a127);
  a127=(a127*a056);
  a104=(a104-a127);
  a127=(a119*a082);
  a081=(a127*a121);
  a104=(a104+a081);
  a081=(a119*a129);
  a109=(a081*a073);
  a104=(a104+a109);
  if (res[0]!=0) res[0][18]=a104;
  a043=(a043*a059);
  a104=(a075*a041);
  a109=(a084*a137);
  a100=(a100*a037);
  a066=(a036*a100);
  a066=(a066*a038);
  a038=(a066*a040);
  a109=(a109-a038);
  a038=(a107*a084);
  a038=(a038*a130);
  a123=(a038*a041);
  a109=(a109-a123);
  a123=(a035*a109);
  a104=(a104-a123);
  a127=(a127*a134);
  a104=(a104-a127);
  a081=(a081*a085);
  a104=(a104+a081);
  a081=(a033*a104);
  a127=(a032*a042);
  a081=(a081-a127);
  a127=(a040*a061);
  a081=(a081-a127);
  a133=(a133+a131);
  a133=(a084*a133);
  a131=(a066*a041);
  a133=(a133+a131);
  a038=(a038*a040);
  a133=(a133-a038);
  a038=(a133*a045);
  a081=(a081-a038);
  a038=(a065*a087);
  a038=(a038*a128);
  a081=(a081+a038);
  a038=(a065*a137);
  a038=(a038*a079);
  a081=(a081+a038);
  a038=(a119*a064);
  a131=(a038*a135);
  a081=(a081+a131);
  a131=(a119*a102);
  a127=(a131*a058);
  a081=(a081+a127);
  a081=(a081*a012);
  a043=(a043+a081);
  a081=(a050*a105);
  a043=(a043+a081);
  a081=(a040*a032);
  a127=(a133*a033);
  a081=(a081+a127);
  a042=(a042*a061);
  a081=(a081-a042);
  a104=(a104*a045);
  a081=(a081+a104);
  a104=(a119*a087);
  a042=(a104*a102);
  a081=(a081-a042);
  a042=(a119*a137);
  a127=(a042*a064);
  a081=(a081+a127);
  a058=(a119*a058);
  a058=(a058*a128);
  a081=(a081-a058);
  a135=(a119*a135);
  a135=(a135*a079);
  a081=(a081+a135);
  a081=(a081*a014);
  a043=(a043+a081);
  a081=(a053*a083);
  a043=(a043+a081);
  a081=(a027*a109);
  a135=(a151*a041);
  a058=(a081+a135);
  a127=(a124*a134);
  a058=(a058-a127);
  a127=(a117*a085);
  a058=(a058+a127);
  a058=(a058*a017);
  a043=(a043+a058);
  a086=(a119*a086);
  a086=(a086*a099);
  a043=(a043+a086);
  a136=(a119*a136);
  a136=(a136*a057);
  a043=(a043+a136);
  a089=(a119*a089);
  a089=(a089*a088);
  a043=(a043-a089);
  a139=(a119*a139);
  a139=(a139*a056);
  a043=(a043-a139);
  a139=(a119*a092);
  a139=(a139*a121);
  a043=(a043-a139);
  a139=(a119*a143);
  a139=(a139*a073);
  a043=(a043-a139);
  if (res[0]!=0) res[0][19]=a043;
  a043=(a040*a075);
  a139=(a133*a035);
  a043=(a043-a139);
  a139=(a104*a129);
  a043=(a043-a139);
  a139=(a042*a082);
  a043=(a043+a139);
  a139=(a033*a043);
  a089=(a032*a048);
  a139=(a139-a089);
  a089=(a041*a061);
  a139=(a139+a089);
  a089=(a109*a045);
  a139=(a139+a089);
  a038=(a038*a144);
  a139=(a139+a038);
  a131=(a131*a093);
  a139=(a139+a131);
  a131=(a119*a085);
  a131=(a131*a128);
  a139=(a139-a131);
  a131=(a119*a134);
  a131=(a131*a079);
  a139=(a139-a131);
  a139=(a139*a012);
  a131=(a047*a059);
  a139=(a139-a131);
  a051=(a051*a105);
  a139=(a139-a051);
  a043=(a043*a045);
  a048=(a048*a061);
  a043=(a043-a048);
  a033=(a033*a109);
  a043=(a043-a033);
  a032=(a032*a041);
  a043=(a043-a032);
  a064=(a065*a064);
  a064=(a064*a134);
  a043=(a043-a064);
  a102=(a065*a102);
  a102=(a102*a085);
  a043=(a043+a102);
  a093=(a119*a093);
  a093=(a093*a128);
  a043=(a043-a093);
  a144=(a119*a144);
  a144=(a144*a079);
  a043=(a043+a144);
  a043=(a043*a014);
  a139=(a139+a043);
  a043=(a054*a083);
  a139=(a139+a043);
  a043=(a027*a133);
  a151=(a151*a040);
  a144=(a043+a151);
  a124=(a124*a137);
  a144=(a144+a124);
  a117=(a117*a087);
  a144=(a144-a117);
  a144=(a144*a017);
  a139=(a139+a144);
  a094=(a119*a094);
  a094=(a094*a099);
  a139=(a139+a094);
  a145=(a119*a145);
  a145=(a145*a057);
  a139=(a139+a145);
  a095=(a119*a095);
  a095=(a095*a088);
  a139=(a139-a095);
  a146=(a119*a146);
  a146=(a146*a056);
  a139=(a139-a146);
  a146=(a119*a098);
  a146=(a146*a121);
  a139=(a139-a146);
  a146=(a119*a149);
  a146=(a146*a073);
  a139=(a139-a146);
  if (res[0]!=0) res[0][20]=a139;
  a028=(a001/a028);
  a139=(a000*a028);
  a146=(a060*a139);
  a095=(a035*a146);
  a084=(a084-a095);
  if (res[0]!=0) res[0][21]=a084;
  a001=(a001/a022);
  a000=(a000*a001);
  a022=(a013*a073);
  a095=(a069*a017);
  a022=(a022+a095);
  a095=(a000*a022);
  a145=(a040*a095);
  a094=(a053*a146);
  a145=(a145-a094);
  if (res[0]!=0) res[0][22]=a145;
  a094=(a095*a041);
  a144=(a054*a146);
  a094=(a094+a144);
  a094=(-a094);
  if (res[0]!=0) res[0][23]=a094;
  a144=(a107*a008);
  a117=(a144*a060);
  a124=casadi_sq(a139);
  a117=(a117*a124);
  a079=(a060*a117);
  a093=(a101*a139);
  a079=(a079-a093);
  a093=(a035*a079);
  a093=(a093-a130);
  a130=(a082*a146);
  a093=(a093+a130);
  if (res[0]!=0) res[0][24]=a093;
  a093=(a053*a079);
  a130=casadi_sq(a000);
  a128=(2.*a013);
  a102=(a128*a069);
  a064=(2.*a017);
  a064=(a064*a073);
  a102=(a102-a064);
  a064=(a130*a102);
  a032=(a064*a022);
  a033=(a000*a013);
  a048=(a033*a121);
  a032=(a032-a048);
  a048=(a000*a111);
  a061=(a048*a017);
  a032=(a032-a061);
  a061=(a040*a032);
  a045=(a087*a095);
  a061=(a061+a045);
  a093=(a093-a061);
  a090=(a090*a146);
  a093=(a093-a090);
  a091=(a091*a146);
  a093=(a093-a091);
  if (res[0]!=0) res[0][25]=a093;
  a093=(a032*a041);
  a091=(a095*a085);
  a093=(a093-a091);
  a091=(a054*a079);
  a093=(a093+a091);
  a097=(a097*a146);
  a093=(a093+a097);
  a096=(a096*a146);
  a093=(a093-a096);
  if (res[0]!=0) res[0][26]=a093;
  a093=(a030*a139);
  a096=(a107*a103);
  a096=(a096*a124);
  a097=(a144*a101);
  a097=(a097*a124);
  a096=(a096-a097);
  a097=-4.;
  a091=(a097*a008);
  a090=(a091*a060);
  a061=(a090*a139);
  a045=(a061*a117);
  a096=(a096+a045);
  a045=(a060*a096);
  a093=(a093-a045);
  a045=(-a101);
  a045=(2.*a045);
  a045=(a045*a117);
  a093=(a093-a045);
  a045=(a035*a093);
  a045=(a045-a066);
  a066=(a129*a146);
  a045=(a045+a066);
  a066=(a107*a082);
  a066=(a066*a079);
  a045=(a045+a066);
  if (res[0]!=0) res[0][27]=a045;
  a045=(a041*a079);
  a066=(a085*a146);
  a045=(a045-a066);
  a045=(a070*a045);
  a066=(a013*a121);
  a051=(a111*a017);
  a066=(a066+a051);
  a066=(a064*a066);
  a051=(a107*a130);
  a131=(a051*a118);
  a051=(a051*a120);
  a131=(a131+a051);
  a051=(a001*a064);
  a051=(a051*a102);
  a131=(a131+a051);
  a051=(a107*a013);
  a038=(a051*a111);
  a038=(a038*a130);
  a131=(a131+a038);
  a038=(a107*a017);
  a089=(a038*a121);
  a089=(a089*a130);
  a131=(a131-a089);
  a089=(a131*a022);
  a066=(a066-a089);
  a089=(a064*a073);
  a136=(a000*a121);
  a089=(a089-a136);
  a089=(a069*a089);
  a066=(a066+a089);
  a089=(a064*a069);
  a089=(a089-a048);
  a089=(a073*a089);
  a066=(a066-a089);
  a089=(a033*a083);
  a066=(a066+a089);
  a089=(a064*a013);
  a089=(a089*a121);
  a066=(a066+a089);
  a089=(a000*a108);
  a086=(a089*a017);
  a066=(a066-a086);
  a086=(a064*a111);
  a086=(a086*a017);
  a066=(a066+a086);
  a086=(a040*a066);
  a045=(a045-a086);
  a086=(a137*a095);
  a045=(a045+a086);
  a086=(a027*a079);
  a058=(a070*a146);
  a086=(a086-a058);
  a058=(a085*a086);
  a045=(a045+a058);
  a092=(a079*a092);
  a045=(a045+a092);
  a092=(a140*a032);
  a045=(a045-a092);
  a092=(a053*a093);
  a045=(a045+a092);
  a142=(a142*a146);
  a045=(a045+a142);
  a141=(a141*a146);
  a045=(a045-a141);
  if (res[0]!=0) res[0][28]=a045;
  a045=(a040*a079);
  a141=(a087*a146);
  a045=(a045+a141);
  a045=(a070*a045);
  a086=(a087*a086);
  a045=(a045-a086);
  a098=(a079*a098);
  a045=(a045+a098);
  a098=(a095*a134);
  a045=(a045+a098);
  a098=(a066*a041);
  a045=(a045+a098);
  a098=(a107*a032);
  a098=(a098*a085);
  a045=(a045-a098);
  a098=(a054*a093);
  a045=(a045+a098);
  a147=(a147*a146);
  a045=(a045-a147);
  a148=(a148*a146);
  a045=(a045-a148);
  if (res[0]!=0) res[0][29]=a045;
  a100=(a100*a037);
  a036=(a036*a100);
  a036=(a036*a039);
  a055=(a055*a007);
  a055=(a006*a055);
  a055=(a055*a011);
  a029=(a029*a055);
  a029=(a029*a139);
  a011=(a097*a060);
  a007=(a011*a124);
  a039=(a091*a139);
  a039=(a039*a117);
  a007=(a007+a039);
  a007=(a101*a007);
  a011=(a011*a139);
  a011=(a011*a117);
  a039=(a107*a101);
  a039=(a039*a124);
  a011=(a011-a039);
  a011=(a060*a011);
  a007=(a007-a011);
  a028=(a107*a028);
  a028=(a028*a103);
  a090=(a090*a117);
  a028=(a028+a090);
  a091=(a091*a101);
  a091=(a091*a139);
  a028=(a028-a091);
  a028=(a117*a028);
  a007=(a007-a028);
  a144=(a144*a030);
  a144=(a144*a124);
  a007=(a007+a144);
  a061=(a061*a096);
  a007=(a007-a061);
  a060=(a060*a007);
  a029=(a029-a060);
  a101=(a119*a101);
  a101=(a101*a096);
  a029=(a029-a101);
  a030=(a119*a030);
  a030=(a030*a117);
  a029=(a029-a030);
  a030=(a035*a029);
  a036=(a036+a030);
  a075=(a075*a146);
  a036=(a036+a075);
  a082=(a065*a082);
  a082=(a082*a093);
  a036=(a036+a082);
  a129=(a065*a129);
  a129=(a129*a079);
  a036=(a036+a129);
  if (res[0]!=0) res[0][30]=a036;
  a036=(a041*a093);
  a129=(a134*a146);
  a036=(a036+a129);
  a129=(a132*a079);
  a036=(a036+a129);
  a036=(a070*a036);
  a129=(2.*a041);
  a129=(a129*a079);
  a132=(a132*a146);
  a129=(a129-a132);
  a129=(a125*a129);
  a036=(a036+a129);
  a129=(a107*a111);
  a132=(a129*a017);
  a128=(a128*a121);
  a132=(a132-a128);
  a132=(a131*a132);
  a128=(a013*a083);
  a082=(a069*a121);
  a128=(a128-a082);
  a082=(a111*a073);
  a128=(a128+a082);
  a082=(a108*a017);
  a128=(a128-a082);
  a128=(a064*a128);
  a132=(a132-a128);
  a128=(a129*a130);
  a082=(a107*a001);
  a075=(a082*a064);
  a030=(a075*a069);
  a128=(a128-a030);
  a128=(a069*a128);
  a118=(a082*a118);
  a120=(a082*a120);
  a118=(a118+a120);
  a120=(a107*a064);
  a030=(a120*a102);
  a118=(a118-a030);
  a030=(a082*a013);
  a030=(a030*a111);
  a118=(a118+a030);
  a082=(a082*a017);
  a082=(a082*a121);
  a118=(a118-a082);
  a118=(a064*a118);
  a128=(a128-a118);
  a118=(a097*a069);
  a118=(a118*a130);
  a082=(a075*a013);
  a118=(a118-a082);
  a118=(a111*a118);
  a128=(a128+a118);
  a118=(a075*a073);
  a107=(a107*a121);
  a107=(a107*a130);
  a118=(a118-a107);
  a118=(a073*a118);
  a128=(a128-a118);
  a097=(a097*a073);
  a097=(a097*a130);
  a075=(a075*a017);
  a097=(a097+a075);
  a097=(a121*a097);
  a128=(a128+a097);
  a001=(a001*a131);
  a001=(a001*a102);
  a128=(a128-a001);
  a051=(a051*a108);
  a051=(a051*a130);
  a128=(a128+a051);
  a038=(a038*a083);
  a038=(a038*a130);
  a128=(a128+a038);
  a128=(a128*a022);
  a132=(a132-a128);
  a128=(a000*a083);
  a022=(a131*a073);
  a128=(a128-a022);
  a064=(-a064);
  a064=(2.*a064);
  a022=(a064*a121);
  a128=(a128-a022);
  a128=(a069*a128);
  a132=(a132+a128);
  a128=(a131*a017);
  a136=(a136+a128);
  a136=(a111*a136);
  a132=(a132-a136);
  a136=(a000*a073);
  a128=(a120*a017);
  a136=(a136-a128);
  a136=(a108*a136);
  a132=(a132+a136);
  a136=(a131*a069);
  a089=(a089+a136);
  a120=(a120*a111);
  a089=(a089+a120);
  a089=(a073*a089);
  a132=(a132+a089);
  a131=(a131*a013);
  a131=(a131-a048);
  a121=(a121*a131);
  a132=(a132-a121);
  a069=(a000*a069);
  a064=(a064*a013);
  a069=(a069+a064);
  a083=(a083*a069);
  a132=(a132+a083);
  a072=(a072*a016);
  a072=(a015*a072);
  a072=(a072*a019);
  a074=(a074*a021);
  a074=(a020*a074);
  a074=(a074*a024);
  a072=(a072+a074);
  a033=(a033*a072);
  a132=(a132+a033);
  a033=(a119*a099);
  a033=(a033*a067);
  a072=(a012*a062);
  a033=(a033-a072);
  a072=4.;
  a074=(a072*a057);
  a074=(a074*a114);
  a033=(a033-a074);
  a033=(a099*a033);
  a074=(a057*a062);
  a024=(a059*a067);
  a074=(a074+a024);
  a024=(2.*a099);
  a024=(a024*a114);
  a074=(a074+a024);
  a074=(a057*a074);
  a033=(a033-a074);
  a074=(a119*a057);
  a024=(a074*a067);
  a021=(2.*a012);
  a019=(a021*a114);
  a024=(a024-a019);
  a059=(a059*a024);
  a033=(a033-a059);
  a059=(a056*a062);
  a024=(a105*a067);
  a059=(a059+a024);
  a024=(-a088);
  a024=(2.*a024);
  a024=(a024*a114);
  a059=(a059-a024);
  a059=(a056*a059);
  a033=(a033-a059);
  a072=(a072*a056);
  a072=(a072*a114);
  a059=(a014*a062);
  a024=(a119*a088);
  a024=(a024*a067);
  a059=(a059+a024);
  a072=(a072-a059);
  a072=(a088*a072);
  a033=(a033-a072);
  a072=(2.*a014);
  a059=(a072*a114);
  a119=(a119*a056);
  a056=(a119*a067);
  a059=(a059+a056);
  a105=(a105*a059);
  a033=(a033-a105);
  a150=(a150-a031);
  a074=(a074*a099);
  a150=(a150+a074);
  a119=(a119*a088);
  a150=(a150+a119);
  a150=(a114*a150);
  a033=(a033-a150);
  a110=(2.*a110);
  a112=(2.*a112);
  a110=(a110+a112);
  a021=(a021*a099);
  a110=(a110+a021);
  a072=(a072*a088);
  a110=(a110-a072);
  a110=(a062*a110);
  a033=(a033-a110);
  a129=(a129*a067);
  a116=(a116*a114);
  a116=(a129-a116);
  a116=(a114*a116);
  a108=(a108*a113);
  a116=(a116+a108);
  a115=(a115*a062);
  a116=(a116+a115);
  a129=(a129*a114);
  a116=(a116+a129);
  a116=(a116*a068);
  a033=(a033-a116);
  a116=(a005*a055);
  a116=(a012*a116);
  a116=(a116*a067);
  a033=(a033-a116);
  a055=(a002*a055);
  a055=(a014*a055);
  a055=(a055*a067);
  a033=(a033+a055);
  a000=(a000*a033);
  a000=(a000*a017);
  a132=(a132-a000);
  a000=(a040*a132);
  a036=(a036-a000);
  a133=(a133*a095);
  a036=(a036+a133);
  a133=(a027*a093);
  a000=(a125*a146);
  a133=(a133-a000);
  a000=(a126*a079);
  a133=(a133+a000);
  a000=(a085*a133);
  a036=(a036+a000);
  a027=(2.*a027);
  a000=(a027*a079);
  a033=(a126*a146);
  a000=(a000-a033);
  a033=(a134*a000);
  a036=(a036-a033);
  a143=(a079*a143);
  a036=(a036+a143);
  a143=(a027*a085);
  a033=(a126*a041);
  a143=(a143+a033);
  a143=(a093*a143);
  a036=(a036+a143);
  a104=(a104*a066);
  a036=(a036+a104);
  a042=(a042*a032);
  a036=(a036-a042);
  a042=(a053*a029);
  a036=(a036+a042);
  a081=(a081*a146);
  a036=(a036-a081);
  a135=(a135*a146);
  a036=(a036-a135);
  if (res[0]!=0) res[0][31]=a036;
  a036=(a040*a093);
  a135=(a137*a146);
  a036=(a036-a135);
  a135=(a140*a079);
  a036=(a036+a135);
  a070=(a070*a036);
  a036=(2.*a040);
  a036=(a036*a079);
  a140=(a140*a146);
  a036=(a036-a140);
  a125=(a125*a036);
  a070=(a070+a125);
  a133=(a087*a133);
  a070=(a070-a133);
  a137=(a137*a000);
  a070=(a070+a137);
  a149=(a079*a149);
  a070=(a070+a149);
  a126=(a126*a040);
  a027=(a027*a087);
  a126=(a126-a027);
  a093=(a093*a126);
  a070=(a070+a093);
  a095=(a095*a109);
  a070=(a070-a095);
  a132=(a132*a041);
  a070=(a070+a132);
  a032=(a065*a032);
  a032=(a032*a134);
  a070=(a070+a032);
  a065=(a065*a066);
  a065=(a065*a085);
  a070=(a070-a065);
  a029=(a054*a029);
  a070=(a070+a029);
  a043=(a043*a146);
  a070=(a070-a043);
  a151=(a151*a146);
  a070=(a070-a151);
  if (res[0]!=0) res[0][32]=a070;
  a004=(a004*a009);
  a006=(a006*a010);
  a005=(a005*a006);
  a004=(a004-a005);
  if (res[1]!=0) res[1][0]=a004;
  a002=(a002*a006);
  a003=(a003*a009);
  a002=(a002+a003);
  if (res[1]!=0) res[1][1]=a002;
  a015=(a015*a018);
  a020=(a020*a023);
  a015=(a015+a020);
  if (res[1]!=0) res[1][2]=a015;
  if (res[2]!=0) res[2][0]=a012;
  if (res[2]!=0) res[2][1]=a014;
  if (res[2]!=0) res[2][2]=a017;
  if (res[3]!=0) res[3][0]=a057;
  if (res[3]!=0) res[3][1]=a138;
  a073=(-a073);
  if (res[3]!=0) res[3][2]=a073;
  if (res[4]!=0) res[4][0]=a034;
  if (res[4]!=0) res[4][1]=a046;
  if (res[4]!=0) res[4][2]=a047;
  if (res[4]!=0) res[4][3]=a049;
  if (res[4]!=0) res[4][4]=a050;
  if (res[4]!=0) res[4][5]=a052;
  if (res[4]!=0) res[4][6]=a035;
  if (res[4]!=0) res[4][7]=a053;
  if (res[4]!=0) res[4][8]=a054;
  if (res[5]!=0) res[5][0]=a084;
  if (res[5]!=0) res[5][1]=a145;
  if (res[5]!=0) res[5][2]=a094;
  a094=arg[1]? arg[1][2] : 0;
  a008=atan(a008);
  a094=(a094+a008);
  a008=arg[1]? arg[1][13] : 0;
  a094=(a094+a008);
  if (res[6]!=0) res[6][0]=a094;
  a146=(-a146);
  if (res[6]!=0) res[6][1]=a146;
  if (res[6]!=0) res[6][2]=a079;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_road(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_road_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_road_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_road_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_road_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_road_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_road_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real platform_road_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_road_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_road";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_road_name_out(casadi_int i) {
  switch (i) {
    case 0: return "platform";
    case 1: return "p_C";
    case 2: return "p_C_dot";
    case 3: return "p_C_ddot";
    case 4: return "R_C";
    case 5: return "w_C";
    case 6: return "yd_psi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_road_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_road_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_road_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_road_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_line:(t,platform_line[6])->(platform[33],p_C[3],p_C_dot[3],p_C_ddot[3],R_C[9],w_C[3],yd_psi[3]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8;
  a0=arg[1]? arg[1][3] : 0;
  if (res[0]!=0) res[0][0]=a0;
  a1=arg[1]? arg[1][4] : 0;
  a2=(-a1);
  if (res[0]!=0) res[0][1]=a2;
  a3=0.;
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a1;
  if (res[0]!=0) res[0][4]=a0;
  if (res[0]!=0) res[0][5]=a3;
  if (res[0]!=0) res[0][6]=a3;
  if (res[0]!=0) res[0][7]=a3;
  a4=1.;
  if (res[0]!=0) res[0][8]=a4;
  a5=arg[1]? arg[1][0] : 0;
  a6=(a0*a5);
  a7=arg[1]? arg[1][1] : 0;
  a8=(a1*a7);
  a6=(a6+a8);
  if (res[0]!=0) res[0][9]=a6;
  a6=(a0*a7);
  a8=(a1*a5);
  a6=(a6-a8);
  if (res[0]!=0) res[0][10]=a6;
  if (res[0]!=0) res[0][11]=a3;
  if (res[0]!=0) res[0][12]=a3;
  if (res[0]!=0) res[0][13]=a3;
  if (res[0]!=0) res[0][14]=a3;
  if (res[0]!=0) res[0][15]=a3;
  if (res[0]!=0) res[0][16]=a3;
  if (res[0]!=0) res[0][17]=a3;
  if (res[0]!=0) res[0][18]=a3;
  if (res[0]!=0) res[0][19]=a3;
  if (res[0]!=0) res[0][20]=a3;
  if (res[0]!=0) res[0][21]=a3;
  if (res[0]!=0) res[0][22]=a3;
  if (res[0]!=0) res[0][23]=a3;
  if (res[0]!=0) res[0][24]=a3;
  if (res[0]!=0) res[0][25]=a3;
  if (res[0]!=0) res[0][26]=a3;
  if (res[0]!=0) res[0][27]=a3;
  if (res[0]!=0) res[0][28]=a3;
  if (res[0]!=0) res[0][29]=a3;
  if (res[0]!=0) res[0][30]=a3;
  if (res[0]!=0) res[0][31]=a3;
  if (res[0]!=0) res[0][32]=a3;
  a6=arg[0]? arg[0][0] : 0;
  a8=(a6*a5);
  if (res[1]!=0) res[1][0]=a8;
  a6=(a6*a7);
  if (res[1]!=0) res[1][1]=a6;
  if (res[1]!=0) res[1][2]=a3;
  if (res[2]!=0) res[2][0]=a5;
  if (res[2]!=0) res[2][1]=a7;
  if (res[2]!=0) res[2][2]=a3;
  if (res[3]!=0) res[3][0]=a3;
  if (res[3]!=0) res[3][1]=a3;
  if (res[3]!=0) res[3][2]=a3;
  if (res[4]!=0) res[4][0]=a0;
  if (res[4]!=0) res[4][1]=a2;
  if (res[4]!=0) res[4][2]=a3;
  if (res[4]!=0) res[4][3]=a1;
  if (res[4]!=0) res[4][4]=a0;
  if (res[4]!=0) res[4][5]=a3;
  if (res[4]!=0) res[4][6]=a3;
  if (res[4]!=0) res[4][7]=a3;
  if (res[4]!=0) res[4][8]=a4;
  if (res[5]!=0) res[5][0]=a3;
  if (res[5]!=0) res[5][1]=a3;
  if (res[5]!=0) res[5][2]=a3;
  a4=arg[1]? arg[1][2] : 0;
  a0=arg[1]? arg[1][5] : 0;
  a4=(a4+a0);
  if (res[6]!=0) res[6][0]=a4;
  if (res[6]!=0) res[6][1]=a3;
  if (res[6]!=0) res[6][2]=a3;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_line(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_line_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_line_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_line_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_line_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_line_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_line_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real platform_line_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_line_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_line";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_line_name_out(casadi_int i) {
  switch (i) {
    case 0: return "platform";
    case 1: return "p_C";
    case 2: return "p_C_dot";
    case 3: return "p_C_ddot";
    case 4: return "R_C";
    case 5: return "w_C";
    case 6: return "yd_psi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_line_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_line_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_line_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_line_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_ship:(t,platform_ship[11])->(platform[33],p_C[3],p_C_dot[3],p_C_ddot[3],R_C[9],w_C[3],yd_psi[3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62;
  a00=arg[1]? arg[1][2] : 0;
  a01=arg[1]? arg[1][8] : 0;
  a02=arg[0]? arg[0][0] : 0;
  a03=arg[1]? arg[1][9] : 0;
  a04=(a02*a03);
  a05=sin(a04);
  a06=(a01*a05);
  a07=cos(a06);
  a08=(a00*a07);
  if (res[0]!=0) res[0][0]=a08;
  a06=sin(a06);
  a09=arg[1]? arg[1][6] : 0;
  a10=arg[1]? arg[1][7] : 0;
  a11=(a02*a10);
  a12=sin(a11);
  a13=(a09*a12);
  a14=sin(a13);
  a15=(a06*a14);
  a16=(a00*a15);
  a13=cos(a13);
  a17=arg[1]? arg[1][3] : 0;
  a18=(a13*a17);
  a16=(a16-a18);
  if (res[0]!=0) res[0][1]=a16;
  a18=(a13*a06);
  a19=(a00*a18);
  a20=(a17*a14);
  a19=(a19+a20);
  if (res[0]!=0) res[0][2]=a19;
  a20=(a07*a17);
  if (res[0]!=0) res[0][3]=a20;
  a21=(a00*a13);
  a15=(a17*a15);
  a21=(a21+a15);
  if (res[0]!=0) res[0][4]=a21;
  a18=(a17*a18);
  a15=(a00*a14);
  a18=(a18-a15);
  if (res[0]!=0) res[0][5]=a18;
  a15=(-a06);
  if (res[0]!=0) res[0][6]=a15;
  a22=(a07*a14);
  if (res[0]!=0) res[0][7]=a22;
  a23=(a07*a13);
  if (res[0]!=0) res[0][8]=a23;
  a24=(a08*a00);
  a25=arg[1]? arg[1][0] : 0;
  a24=(a24*a25);
  a26=arg[1]? arg[1][4] : 0;
  a27=arg[1]? arg[1][5] : 0;
  a28=(a26*a27);
  a29=(a02*a27);
  a30=cos(a29);
  a28=(a28*a30);
  a31=(a06*a28);
  a24=(a24-a31);
  a31=(a20*a17);
  a31=(a31*a25);
  a24=(a24+a31);
  if (res[0]!=0) res[0][9]=a24;
  a24=(a22*a28);
  a31=(a16*a00);
  a31=(a31*a25);
  a24=(a24+a31);
  a31=(a21*a17);
  a31=(a31*a25);
  a24=(a24+a31);
  if (res[0]!=0) res[0][10]=a24;
  a24=(a23*a28);
  a31=(a19*a00);
  a31=(a31*a25);
  a24=(a24+a31);
  a31=(a18*a17);
  a31=(a31*a25);
  a24=(a24+a31);
  if (res[0]!=0) res[0][11]=a24;
  a24=casadi_sq(a27);
  a31=(a26*a24);
  a29=sin(a29);
  a31=(a31*a29);
  a32=(a06*a31);
  a33=(a01*a03);
  a04=cos(a04);
  a33=(a33*a04);
  a34=(a33*a07);
  a35=(a34*a28);
  a32=(a32-a35);
  a35=(a33*a06);
  a36=(a00*a35);
  a36=(a36*a00);
  a36=(a36*a25);
  a32=(a32-a36);
  a36=(a35*a17);
  a36=(a36*a17);
  a36=(a36*a25);
  a32=(a32-a36);
  if (res[0]!=0) res[0][12]=a32;
  a32=(a09*a10);
  a11=cos(a11);
  a32=(a32*a11);
  a36=(a32*a13);
  a37=(a07*a36);
  a38=(a35*a14);
  a37=(a37-a38);
  a38=(a37*a28);
  a39=(a22*a31);
  a38=(a38-a39);
  a39=(a06*a36);
  a40=(a34*a14);
  a39=(a39+a40);
  a40=(a00*a39);
  a41=(a32*a14);
  a42=(a41*a17);
  a40=(a40+a42);
  a40=(a40*a00);
  a40=(a40*a25);
  a38=(a38+a40);
  a39=(a17*a39);
  a40=(a00*a41);
  a39=(a39-a40);
  a39=(a39*a17);
  a39=(a39*a25);
  a38=(a38+a39);
  if (res[0]!=0) res[0][13]=a38;
  a38=(a13*a34);
  a39=(a41*a06);
  a38=(a38-a39);
  a39=(a00*a38);
  a40=(a17*a36);
  a39=(a39+a40);
  a39=(a39*a00);
  a39=(a39*a25);
  a40=(a23*a31);
  a42=(a07*a41);
  a43=(a35*a13);
  a42=(a42+a43);
  a43=(a42*a28);
  a40=(a40+a43);
  a39=(a39-a40);
  a38=(a17*a38);
  a40=(a00*a36);
  a38=(a38-a40);
  a38=(a38*a17);
  a38=(a38*a25);
  a39=(a39+a38);
  if (res[0]!=0) res[0][14]=a39;
  a24=(a24*a27);
  a39=(a26*a24);
  a39=(a39*a30);
  a30=(a06*a39);
  a38=casadi_sq(a03);
  a40=(a01*a38);
  a40=(a40*a05);
  a43=(a40*a07);
  a44=casadi_sq(a33);
  a45=(a44*a06);
  a46=(a43+a45);
  a47=(a46*a28);
  a30=(a30+a47);
  a47=(-a34);
  a47=(2.*a47);
  a47=(a47*a31);
  a30=(a30-a47);
  a47=(a40*a06);
  a44=(a44*a07);
  a47=(a47-a44);
  a44=(a00*a47);
  a44=(a44*a00);
  a44=(a44*a25);
  a30=(a30+a44);
  a44=(a47*a17);
  a44=(a44*a17);
  a44=(a44*a25);
  a30=(a30+a44);
  if (res[0]!=0) res[0][15]=a30;
  a30=(a47*a14);
  a44=casadi_sq(a10);
  a48=(a09*a44);
  a48=(a48*a12);
  a49=(a48*a13);
  a50=casadi_sq(a32);
  a51=(a50*a14);
  a52=(a49+a51);
  a53=(a07*a52);
  a30=(a30-a53);
  a53=(-a35);
  a53=(2.*a53);
  a54=(a53*a36);
  a30=(a30+a54);
  a54=(a30*a28);
  a55=(a22*a39);
  a54=(a54-a55);
  a55=(2.*a37);
  a55=(a55*a31);
  a54=(a54-a55);
  a55=(2.*a34);
  a55=(a55*a36);
  a56=(a06*a52);
  a57=(a46*a14);
  a56=(a56+a57);
  a55=(a55-a56);
  a56=(a00*a55);
  a57=(a48*a14);
  a50=(a50*a13);
  a57=(a57-a50);
  a50=(a57*a17);
  a56=(a56-a50);
  a56=(a56*a00);
  a56=(a56*a25);
  a54=(a54+a56);
  a56=(a00*a57);
  a55=(a17*a55);
  a56=(a56+a55);
  a56=(a56*a17);
  a56=(a56*a25);
  a54=(a54+a56);
  if (res[0]!=0) res[0][16]=a54;
  a54=(a07*a57);
  a56=(a47*a13);
  a54=(a54+a56);
  a53=(a53*a41);
  a54=(a54-a53);
  a53=(a54*a28);
  a56=(a23*a39);
  a53=(a53-a56);
  a56=(-a42);
  a56=(2.*a56);
  a56=(a56*a31);
  a53=(a53-a56);
  a56=(a57*a06);
  a55=(a13*a46);
  a56=(a56-a55);
  a55=(-a41);
  a55=(2.*a55);
  a50=(a55*a34);
  a56=(a56+a50);
  a50=(a00*a56);
  a58=(a17*a52);
  a50=(a50-a58);
  a50=(a50*a00);
  a50=(a50*a25);
  a53=(a53+a50);
  a56=(a17*a56);
  a50=(a00*a52);
  a56=(a56+a50);
  a56=(a56*a17);
  a56=(a56*a25);
  a53=(a53+a56);
  if (res[0]!=0) res[0][17]=a53;
  a53=3.;
  a56=(a53*a34);
  a50=(a56*a39);
  a24=(a24*a27);
  a24=(a26*a24);
  a24=(a24*a29);
  a27=(a06*a24);
  a58=(a33*a47);
  a38=(a38*a03);
  a59=(a01*a38);
  a59=(a59*a04);
  a04=(a59*a07);
  a58=(a58-a04);
  a04=-2.;
  a60=(a04*a33);
  a60=(a60*a40);
  a61=(a60*a06);
  a58=(a58-a61);
  a61=(a58*a28);
  a27=(a27+a61);
  a50=(a50-a27);
  a27=(a53*a46);
  a61=(a27*a31);
  a50=(a50-a61);
  a45=(a45+a43);
  a45=(a33*a45);
  a43=(a59*a06);
  a45=(a45+a43);
  a60=(a60*a07);
  a45=(a45-a60);
  a60=(a00*a45);
  a60=(a60*a00);
  a60=(a60*a25);
  a50=(a50+a60);
  a60=(a45*a17);
  a60=(a60*a17);
  a60=(a60*a25);
  a50=(a50+a60);
  if (res[0]!=0) res[0][18]=a50;
  a50=(a22*a24);
  a60=(a32*a57);
  a44=(a44*a10);
  a43=(a09*a44);
  a43=(a43*a11);
  a11=(a43*a13);
  a60=(a60-a11);
  a11=(a04*a32);
  a11=(a11*a48);
  a61=(a11*a14);
  a60=(a60-a61);
  a61=(a07*a60);
  a62=(a45*a14);
  a61=(a61+a62);
  a35=(a53*a35);
  a62=(a35*a52);
  a61=(a61+a62);
  a47=(a53*a47);
  a62=(a47*a36);
  a61=(a61+a62);
  a61=(a61*a28);
  a50=(a50+a61);
  a37=(a53*a37);
  a37=(a37*a39);
  a50=(a50-a37);
  a30=(a53*a30);
  a30=(a30*a31);
  a50=(a50-a30);
  a30=(a06*a60);
  a37=(a58*a14);
  a30=(a30+a37);
  a56=(a56*a52);
  a30=(a30-a56);
  a27=(a27*a36);
  a30=(a30-a27);
  a27=(a00*a30);
  a51=(a51+a49);
  a51=(a32*a51);
  a49=(a43*a14);
  a51=(a51+a49);
  a11=(a11*a13);
  a51=(a51-a11);
  a11=(a51*a17);
  a27=(a27-a11);
  a27=(a27*a00);
  a27=(a27*a25);
  a50=(a50+a27);
  a27=(a00*a51);
  a30=(a17*a30);
  a27=(a27+a30);
  a27=(a27*a17);
  a27=(a27*a25);
  a50=(a50+a27);
  if (res[0]!=0) res[0][19]=a50;
  a24=(a23*a24);
  a07=(a07*a51);
  a45=(a45*a13);
  a07=(a07+a45);
  a35=(a35*a57);
  a07=(a07-a35);
  a47=(a47*a41);
  a07=(a07-a47);
  a07=(a07*a28);
  a24=(a24+a07);
  a42=(a53*a42);
  a42=(a42*a39);
  a24=(a24+a42);
  a54=(a53*a54);
  a54=(a54*a31);
  a24=(a24-a54);
  a58=(a13*a58);
  a06=(a51*a06);
  a58=(a58+a06);
  a06=(a53*a41);
  a46=(a06*a46);
  a58=(a58+a46);
  a53=(a53*a57);
  a34=(a53*a34);
  a58=(a58+a34);
  a34=(a00*a58);
  a46=(a17*a60);
  a34=(a34+a46);
  a34=(a34*a00);
  a34=(a34*a25);
  a24=(a24+a34);
  a58=(a17*a58);
  a34=(a00*a60);
  a58=(a58-a34);
  a58=(a58*a17);
  a58=(a58*a25);
  a24=(a24+a58);
  if (res[0]!=0) res[0][20]=a24;
  if (res[0]!=0) res[0][21]=a32;
  a24=(a13*a33);
  if (res[0]!=0) res[0][22]=a24;
  a58=(a33*a14);
  a58=(-a58);
  if (res[0]!=0) res[0][23]=a58;
  a48=(-a48);
  if (res[0]!=0) res[0][24]=a48;
  a48=(a13*a40);
  a41=(a41*a33);
  a48=(a48+a41);
  a48=(-a48);
  if (res[0]!=0) res[0][25]=a48;
  a48=(a40*a14);
  a41=(a33*a36);
  a48=(a48-a41);
  if (res[0]!=0) res[0][26]=a48;
  a43=(-a43);
  if (res[0]!=0) res[0][27]=a43;
  a57=(a57*a33);
  a43=(a13*a59);
  a57=(a57-a43);
  a55=(a55*a40);
  a57=(a57-a55);
  if (res[0]!=0) res[0][28]=a57;
  a57=(a33*a52);
  a55=(a59*a14);
  a57=(a57+a55);
  a04=(a04*a40);
  a04=(a04*a36);
  a57=(a57-a04);
  if (res[0]!=0) res[0][29]=a57;
  a44=(a44*a10);
  a09=(a09*a44);
  a09=(a09*a12);
  if (res[0]!=0) res[0][30]=a09;
  a38=(a38*a03);
  a01=(a01*a38);
  a01=(a01*a05);
  a13=(a13*a01);
  a51=(a51*a33);
  a13=(a13+a51);
  a06=(a06*a59);
  a13=(a13+a06);
  a53=(a53*a40);
  a13=(a13-a53);
  if (res[0]!=0) res[0][31]=a13;
  a13=-3.;
  a40=(a13*a40);
  a40=(a40*a52);
  a33=(a33*a60);
  a01=(a01*a14);
  a33=(a33+a01);
  a40=(a40-a33);
  a13=(a13*a59);
  a13=(a13*a36);
  a40=(a40-a13);
  if (res[0]!=0) res[0][32]=a40;
  a00=(a00*a25);
  a40=(a00*a02);
  if (res[1]!=0) res[1][0]=a40;
  a17=(a17*a25);
  a02=(a17*a02);
  if (res[1]!=0) res[1][1]=a02;
  a26=(a26*a29);
  if (res[1]!=0) res[1][2]=a26;
  if (res[2]!=0) res[2][0]=a00;
  if (res[2]!=0) res[2][1]=a17;
  if (res[2]!=0) res[2][2]=a28;
  a28=0.;
  if (res[3]!=0) res[3][0]=a28;
  if (res[3]!=0) res[3][1]=a28;
  a31=(-a31);
  if (res[3]!=0) res[3][2]=a31;
  if (res[4]!=0) res[4][0]=a08;
  if (res[4]!=0) res[4][1]=a16;
  if (res[4]!=0) res[4][2]=a19;
  if (res[4]!=0) res[4][3]=a20;
  if (res[4]!=0) res[4][4]=a21;
  if (res[4]!=0) res[4][5]=a18;
  if (res[4]!=0) res[4][6]=a15;
  if (res[4]!=0) res[4][7]=a22;
  if (res[4]!=0) res[4][8]=a23;
  if (res[5]!=0) res[5][0]=a32;
  if (res[5]!=0) res[5][1]=a24;
  if (res[5]!=0) res[5][2]=a58;
  a58=arg[1]? arg[1][1] : 0;
  a24=arg[1]? arg[1][10] : 0;
  a58=(a58+a24);
  if (res[6]!=0) res[6][0]=a58;
  if (res[6]!=0) res[6][1]=a28;
  if (res[6]!=0) res[6][2]=a28;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_ship(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_ship_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_ship_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_ship_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_ship_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_ship_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_ship_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real platform_ship_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_ship_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_ship";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_ship_name_out(casadi_int i) {
  switch (i) {
    case 0: return "platform";
    case 1: return "p_C";
    case 2: return "p_C_dot";
    case 3: return "p_C_ddot";
    case 4: return "R_C";
    case 5: return "w_C";
    case 6: return "yd_psi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_ship_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_ship_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_ship_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_ship_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_hover:(t,platform_hover[5])->(platform[33],p_C[3],p_C_dot[3],p_C_ddot[3],R_C[9],w_C[3],yd_psi[3]) */
static int casadi_f3(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54;
  a00=arg[1]? arg[1][3] : 0;
  a01=4.;
  a02=arg[0]? arg[0][0] : 0;
  a03=arg[1]? arg[1][0] : 0;
  a02=(a02*a03);
  a01=(a01*a02);
  a04=cos(a01);
  a05=(a00*a04);
  a06=cos(a05);
  if (res[0]!=0) res[0][0]=a06;
  a05=sin(a05);
  a07=3.;
  a08=(a07*a02);
  a09=sin(a08);
  a10=(a00*a09);
  a11=sin(a10);
  a12=(a05*a11);
  if (res[0]!=0) res[0][1]=a12;
  a10=cos(a10);
  a13=(a10*a05);
  if (res[0]!=0) res[0][2]=a13;
  a14=0.;
  if (res[0]!=0) res[0][3]=a14;
  if (res[0]!=0) res[0][4]=a10;
  a15=(-a11);
  if (res[0]!=0) res[0][5]=a15;
  a16=(-a05);
  if (res[0]!=0) res[0][6]=a16;
  a17=(a06*a11);
  if (res[0]!=0) res[0][7]=a17;
  a18=(a06*a10);
  if (res[0]!=0) res[0][8]=a18;
  a19=arg[1]? arg[1][1] : 0;
  a20=(a19*a03);
  a21=sin(a02);
  a22=(a20*a21);
  a23=(a06*a22);
  a23=(-a23);
  if (res[0]!=0) res[0][9]=a23;
  a02=cos(a02);
  a20=(a20*a02);
  a23=(a10*a20);
  a24=(a22*a12);
  a23=(a23-a24);
  if (res[0]!=0) res[0][10]=a23;
  a23=(a11*a20);
  a24=(a22*a13);
  a23=(a23+a24);
  a23=(-a23);
  if (res[0]!=0) res[0][11]=a23;
  a23=-4.;
  a23=(a23*a00);
  a23=(a23*a03);
  a01=sin(a01);
  a23=(a23*a01);
  a24=(a23*a05);
  a25=(a24*a22);
  a26=casadi_sq(a03);
  a27=(a19*a26);
  a28=(a27*a02);
  a29=(a06*a28);
  a25=(a25-a29);
  if (res[0]!=0) res[0][12]=a25;
  a27=(a27*a21);
  a25=(a10*a27);
  a29=(a07*a00);
  a29=(a29*a03);
  a08=cos(a08);
  a29=(a29*a08);
  a30=(a29*a11);
  a31=(a30*a20);
  a25=(a25+a31);
  a31=(a29*a10);
  a32=(a05*a31);
  a33=(a23*a06);
  a34=(a33*a11);
  a32=(a32+a34);
  a34=(a22*a32);
  a25=(a25+a34);
  a34=(a28*a12);
  a25=(a25+a34);
  a25=(-a25);
  if (res[0]!=0) res[0][13]=a25;
  a25=(a11*a27);
  a34=(a31*a20);
  a25=(a25-a34);
  a34=(a10*a33);
  a35=(a30*a05);
  a34=(a34-a35);
  a35=(a22*a34);
  a25=(a25-a35);
  a35=(a28*a13);
  a25=(a25-a35);
  if (res[0]!=0) res[0][14]=a25;
  a25=(a26*a03);
  a35=(a19*a25);
  a36=(a35*a21);
  a37=(a06*a36);
  a38=-16.;
  a38=(a38*a00);
  a38=(a38*a26);
  a38=(a38*a04);
  a39=(a38*a05);
  a40=casadi_sq(a23);
  a41=(a40*a06);
  a39=(a39+a41);
  a41=(a39*a22);
  a37=(a37+a41);
  a41=(-a24);
  a41=(2.*a41);
  a41=(a41*a28);
  a37=(a37-a41);
  if (res[0]!=0) res[0][15]=a37;
  a37=(a36*a12);
  a35=(a35*a02);
  a41=(a10*a35);
  a42=-9.;
  a42=(a42*a00);
  a42=(a42*a26);
  a42=(a42*a09);
  a26=(a42*a11);
  a43=casadi_sq(a29);
  a44=(a43*a10);
  a26=(a26+a44);
  a44=(a26*a20);
  a41=(a41+a44);
  a44=(a42*a10);
  a43=(a43*a11);
  a45=(a44-a43);
  a46=(a05*a45);
  a47=(a38*a06);
  a40=(a40*a05);
  a48=(a47-a40);
  a49=(a48*a11);
  a46=(a46+a49);
  a49=(2.*a33);
  a49=(a49*a31);
  a46=(a46+a49);
  a49=(a22*a46);
  a41=(a41+a49);
  a37=(a37-a41);
  a41=(-a30);
  a41=(2.*a41);
  a49=(a41*a27);
  a37=(a37-a49);
  a49=(-a28);
  a50=(2.*a49);
  a51=(a50*a32);
  a37=(a37+a51);
  if (res[0]!=0) res[0][16]=a37;
  a37=(a11*a35);
  a51=(a45*a20);
  a37=(a37-a51);
  a51=(a10*a48);
  a52=(a26*a05);
  a51=(a51-a52);
  a52=(a41*a33);
  a51=(a51+a52);
  a52=(a22*a51);
  a37=(a37-a52);
  a52=(a36*a13);
  a37=(a37+a52);
  a52=(-a31);
  a52=(2.*a52);
  a52=(a52*a27);
  a37=(a37-a52);
  a50=(a50*a34);
  a37=(a37+a50);
  if (res[0]!=0) res[0][17]=a37;
  a03=(a25*a03);
  a37=(a19*a03);
  a50=(a37*a02);
  a52=(a06*a50);
  a40=(a40-a47);
  a40=(a23*a40);
  a47=64.;
  a47=(a47*a00);
  a47=(a47*a25);
  a47=(a47*a01);
  a01=(a47*a05);
  a40=(a40-a01);
  a01=-2.;
  a53=(a01*a23);
  a53=(a53*a38);
  a54=(a53*a06);
  a40=(a40+a54);
  a40=(a40*a22);
  a52=(a52-a40);
  a24=(a07*a24);
  a24=(a24*a36);
  a52=(a52-a24);
  a24=(a07*a39);
  a24=(a24*a28);
  a52=(a52+a24);
  if (res[0]!=0) res[0][18]=a52;
  a37=(a37*a21);
  a52=(a10*a37);
  a43=(a43-a44);
  a43=(a29*a43);
  a44=-27.;
  a44=(a44*a00);
  a44=(a44*a25);
  a44=(a44*a08);
  a08=(a44*a11);
  a43=(a43-a08);
  a08=(a01*a29);
  a08=(a08*a42);
  a25=(a08*a10);
  a43=(a43+a25);
  a25=(a43*a20);
  a52=(a52+a25);
  a25=(a44*a10);
  a24=(a29*a26);
  a25=(a25-a24);
  a08=(a08*a11);
  a25=(a25+a08);
  a08=(a05*a25);
  a24=(a47*a06);
  a39=(a23*a39);
  a24=(a24-a39);
  a53=(a53*a05);
  a24=(a24+a53);
  a53=(a24*a11);
  a08=(a08+a53);
  a53=(a07*a33);
  a53=(a53*a45);
  a08=(a08+a53);
  a53=(a07*a48);
  a53=(a53*a31);
  a08=(a08+a53);
  a08=(a22*a08);
  a52=(a52-a08);
  a08=(a50*a12);
  a52=(a52+a08);
  a08=(a07*a30);
  a53=(a08*a35);
  a52=(a52+a53);
  a53=(a07*a26);
  a39=(a53*a27);
  a52=(a52+a39);
  a28=(a07*a28);
  a46=(a28*a46);
  a52=(a52-a46);
  a36=(a07*a36);
  a32=(a36*a32);
  a52=(a52+a32);
  if (res[0]!=0) res[0][19]=a52;
  a50=(a50*a13);
  a37=(a11*a37);
  a52=(a25*a20);
  a37=(a37+a52);
  a24=(a10*a24);
  a05=(a43*a05);
  a24=(a24+a05);
  a48=(a08*a48);
  a24=(a24-a48);
  a33=(a53*a33);
  a24=(a24-a33);
  a24=(a22*a24);
  a37=(a37+a24);
  a50=(a50-a37);
  a37=(a07*a31);
  a37=(a37*a35);
  a50=(a50+a37);
  a07=(a07*a45);
  a07=(a07*a27);
  a50=(a50+a07);
  a28=(a28*a51);
  a50=(a50-a28);
  a36=(a36*a34);
  a50=(a50+a36);
  if (res[0]!=0) res[0][20]=a50;
  if (res[0]!=0) res[0][21]=a29;
  a50=(a10*a23);
  if (res[0]!=0) res[0][22]=a50;
  a36=(a23*a11);
  a36=(-a36);
  if (res[0]!=0) res[0][23]=a36;
  if (res[0]!=0) res[0][24]=a42;
  a42=(a10*a38);
  a30=(a30*a23);
  a42=(a42-a30);
  if (res[0]!=0) res[0][25]=a42;
  a42=(a23*a31);
  a30=(a38*a11);
  a42=(a42+a30);
  a42=(-a42);
  if (res[0]!=0) res[0][26]=a42;
  if (res[0]!=0) res[0][27]=a44;
  a44=(a10*a47);
  a26=(a26*a23);
  a44=(a44-a26);
  a41=(a41*a38);
  a44=(a44+a41);
  if (res[0]!=0) res[0][28]=a44;
  a01=(a01*a38);
  a01=(a01*a31);
  a44=(a23*a45);
  a41=(a47*a11);
  a44=(a44+a41);
  a01=(a01-a44);
  if (res[0]!=0) res[0][29]=a01;
  a01=81.;
  a01=(a01*a00);
  a01=(a01*a03);
  a01=(a01*a09);
  if (res[0]!=0) res[0][30]=a01;
  a01=256.;
  a01=(a01*a00);
  a01=(a01*a03);
  a01=(a01*a04);
  a04=(a10*a01);
  a43=(a43*a23);
  a04=(a04+a43);
  a08=(a08*a47);
  a04=(a04-a08);
  a53=(a53*a38);
  a04=(a04-a53);
  if (res[0]!=0) res[0][31]=a04;
  a04=-3.;
  a38=(a04*a38);
  a38=(a38*a45);
  a23=(a23*a25);
  a01=(a01*a11);
  a23=(a23+a01);
  a38=(a38-a23);
  a04=(a04*a47);
  a04=(a04*a31);
  a38=(a38+a04);
  if (res[0]!=0) res[0][32]=a38;
  a02=(a19*a02);
  if (res[1]!=0) res[1][0]=a02;
  a19=(a19*a21);
  if (res[1]!=0) res[1][1]=a19;
  a19=arg[1]? arg[1][2] : 0;
  if (res[1]!=0) res[1][2]=a19;
  a22=(-a22);
  if (res[2]!=0) res[2][0]=a22;
  if (res[2]!=0) res[2][1]=a20;
  if (res[2]!=0) res[2][2]=a14;
  if (res[3]!=0) res[3][0]=a49;
  a27=(-a27);
  if (res[3]!=0) res[3][1]=a27;
  if (res[3]!=0) res[3][2]=a14;
  if (res[4]!=0) res[4][0]=a06;
  if (res[4]!=0) res[4][1]=a12;
  if (res[4]!=0) res[4][2]=a13;
  if (res[4]!=0) res[4][3]=a14;
  if (res[4]!=0) res[4][4]=a10;
  if (res[4]!=0) res[4][5]=a15;
  if (res[4]!=0) res[4][6]=a16;
  if (res[4]!=0) res[4][7]=a17;
  if (res[4]!=0) res[4][8]=a18;
  if (res[5]!=0) res[5][0]=a29;
  if (res[5]!=0) res[5][1]=a50;
  if (res[5]!=0) res[5][2]=a36;
  a36=arg[1]? arg[1][4] : 0;
  if (res[6]!=0) res[6][0]=a36;
  if (res[6]!=0) res[6][1]=a14;
  if (res[6]!=0) res[6][2]=a14;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_hover(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f3(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_hover_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_hover_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_hover_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_hover_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_hover_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_hover_n_out(void) { return 7;}

CASADI_SYMBOL_EXPORT casadi_real platform_hover_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_hover_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_hover";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_hover_name_out(casadi_int i) {
  switch (i) {
    case 0: return "platform";
    case 1: return "p_C";
    case 2: return "p_C_dot";
    case 3: return "p_C_ddot";
    case 4: return "R_C";
    case 5: return "w_C";
    case 6: return "yd_psi";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_hover_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_hover_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s2;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    case 3: return casadi_s3;
    case 4: return casadi_s4;
    case 5: return casadi_s3;
    case 6: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_hover_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 7;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_hover_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 7*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_road_position:(t,platform_road[14])->(p_C[3],p_C_dot[3],p_C_ddot[3]) */
static int casadi_f4(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17;
  a00=arg[1]? arg[1][3] : 0;
  a01=arg[1]? arg[1][0] : 0;
  a02=(a00*a01);
  a03=arg[0]? arg[0][0] : 0;
  a04=(a02*a03);
  a05=arg[1]? arg[1][4] : 0;
  a06=arg[1]? arg[1][5] : 0;
  a07=arg[1]? arg[1][6] : 0;
  a08=(a03*a07);
  a09=sin(a08);
  a10=(a06*a09);
  a11=(a05*a10);
  a04=(a04-a11);
  if (res[0]!=0) res[0][0]=a04;
  a10=(a00*a10);
  a01=(a05*a01);
  a04=(a01*a03);
  a10=(a10+a04);
  if (res[0]!=0) res[0][1]=a10;
  a10=arg[1]? arg[1][9] : 0;
  a04=arg[1]? arg[1][10] : 0;
  a11=(a03*a04);
  a12=sin(a11);
  a13=(a10*a12);
  a14=arg[1]? arg[1][7] : 0;
  a15=arg[1]? arg[1][8] : 0;
  a03=(a03*a15);
  a16=sin(a03);
  a17=(a14*a16);
  a13=(a13+a17);
  if (res[0]!=0) res[0][2]=a13;
  a13=(a06*a07);
  a08=cos(a08);
  a13=(a13*a08);
  a08=(a05*a13);
  a02=(a02-a08);
  if (res[1]!=0) res[1][0]=a02;
  a13=(a00*a13);
  a13=(a13+a01);
  if (res[1]!=0) res[1][1]=a13;
  a13=(a10*a04);
  a11=cos(a11);
  a13=(a13*a11);
  a11=(a14*a15);
  a03=cos(a03);
  a11=(a11*a03);
  a13=(a13+a11);
  if (res[1]!=0) res[1][2]=a13;
  a07=casadi_sq(a07);
  a06=(a06*a07);
  a06=(a06*a09);
  a05=(a05*a06);
  if (res[2]!=0) res[2][0]=a05;
  a00=(a00*a06);
  a00=(-a00);
  if (res[2]!=0) res[2][1]=a00;
  a04=casadi_sq(a04);
  a10=(a10*a04);
  a10=(a10*a12);
  a15=casadi_sq(a15);
  a14=(a14*a15);
  a14=(a14*a16);
  a10=(a10+a14);
  a10=(-a10);
  if (res[2]!=0) res[2][2]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_road_position(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f4(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_road_position_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_road_position_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_road_position_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_road_position_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_road_position_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_road_position_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real platform_road_position_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_road_position_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_road";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_road_position_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p_C";
    case 1: return "p_C_dot";
    case 2: return "p_C_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_road_position_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_road_position_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_road_position_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_road_position_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_line_position:(t,platform_line[6])->(p_C[3],p_C_dot[3],p_C_ddot[3]) */
static int casadi_f5(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2;
  a0=arg[0]? arg[0][0] : 0;
  a1=arg[1]? arg[1][0] : 0;
  a2=(a0*a1);
  if (res[0]!=0) res[0][0]=a2;
  a2=arg[1]? arg[1][1] : 0;
  a0=(a0*a2);
  if (res[0]!=0) res[0][1]=a0;
  a0=0.;
  if (res[0]!=0) res[0][2]=a0;
  if (res[1]!=0) res[1][0]=a1;
  if (res[1]!=0) res[1][1]=a2;
  if (res[1]!=0) res[1][2]=a0;
  if (res[2]!=0) res[2][0]=a0;
  if (res[2]!=0) res[2][1]=a0;
  if (res[2]!=0) res[2][2]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_line_position(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f5(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_line_position_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_line_position_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_line_position_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_line_position_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_line_position_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_line_position_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real platform_line_position_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_line_position_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_line";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_line_position_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p_C";
    case 1: return "p_C_dot";
    case 2: return "p_C_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_line_position_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s5;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_line_position_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_line_position_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_line_position_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_ship_position:(t,platform_ship[11])->(p_C[3],p_C_dot[3],p_C_ddot[3]) */
static int casadi_f6(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5, a6;
  a0=arg[1]? arg[1][2] : 0;
  a1=arg[1]? arg[1][0] : 0;
  a0=(a0*a1);
  a2=arg[0]? arg[0][0] : 0;
  a3=(a0*a2);
  if (res[0]!=0) res[0][0]=a3;
  a3=arg[1]? arg[1][3] : 0;
  a3=(a3*a1);
  a1=(a3*a2);
  if (res[0]!=0) res[0][1]=a1;
  a1=arg[1]? arg[1][4] : 0;
  a4=arg[1]? arg[1][5] : 0;
  a2=(a2*a4);
  a5=sin(a2);
  a6=(a1*a5);
  if (res[0]!=0) res[0][2]=a6;
  if (res[1]!=0) res[1][0]=a0;
  if (res[1]!=0) res[1][1]=a3;
  a3=(a1*a4);
  a2=cos(a2);
  a3=(a3*a2);
  if (res[1]!=0) res[1][2]=a3;
  a3=0.;
  if (res[2]!=0) res[2][0]=a3;
  if (res[2]!=0) res[2][1]=a3;
  a4=casadi_sq(a4);
  a1=(a1*a4);
  a1=(a1*a5);
  a1=(-a1);
  if (res[2]!=0) res[2][2]=a1;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_ship_position(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f6(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_ship_position_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_ship_position_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_ship_position_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_ship_position_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_ship_position_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_ship_position_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real platform_ship_position_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_ship_position_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_ship";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_ship_position_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p_C";
    case 1: return "p_C_dot";
    case 2: return "p_C_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_ship_position_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_ship_position_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_ship_position_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_ship_position_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* platform_hover_position:(t,platform_hover[5])->(p_C[3],p_C_dot[3],p_C_ddot[3]) */
static int casadi_f7(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=arg[1]? arg[1][1] : 0;
  a1=arg[0]? arg[0][0] : 0;
  a2=arg[1]? arg[1][0] : 0;
  a1=(a1*a2);
  a3=cos(a1);
  a4=(a0*a3);
  if (res[0]!=0) res[0][0]=a4;
  a1=sin(a1);
  a4=(a0*a1);
  if (res[0]!=0) res[0][1]=a4;
  a4=arg[1]? arg[1][2] : 0;
  if (res[0]!=0) res[0][2]=a4;
  a4=(a0*a2);
  a5=(a4*a1);
  a5=(-a5);
  if (res[1]!=0) res[1][0]=a5;
  a4=(a4*a3);
  if (res[1]!=0) res[1][1]=a4;
  a4=0.;
  if (res[1]!=0) res[1][2]=a4;
  a2=casadi_sq(a2);
  a0=(a0*a2);
  a3=(a0*a3);
  a3=(-a3);
  if (res[2]!=0) res[2][0]=a3;
  a0=(a0*a1);
  a0=(-a0);
  if (res[2]!=0) res[2][1]=a0;
  if (res[2]!=0) res[2][2]=a4;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_hover_position(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f7(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int platform_hover_position_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void platform_hover_position_release(int mem) {
}

CASADI_SYMBOL_EXPORT void platform_hover_position_incref(void) {
}

CASADI_SYMBOL_EXPORT void platform_hover_position_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int platform_hover_position_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int platform_hover_position_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real platform_hover_position_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_hover_position_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "platform_hover";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* platform_hover_position_name_out(casadi_int i) {
  switch (i) {
    case 0: return "p_C";
    case 1: return "p_C_dot";
    case 2: return "p_C_ddot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_hover_position_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s7;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* platform_hover_position_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int platform_hover_position_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int platform_hover_position_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* plan_task:(t,plan_task[25])->(yd_l[5],yd_phi[5],yd_delta[5],yd_f_L[3]) */
static int casadi_f8(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  casadi_real a96, a97, a98;
  a00=arg[1]? arg[1][18] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=arg[1]? arg[1][3] : 0;
  a02=(a01-a02);
  a03=arg[1]? arg[1][4] : 0;
  a02=(a02/a03);
  a03=0.;
  a04=casadi_fmax(a02,a03);
  a05=1.;
  a04=casadi_fmin(a04,a05);
  a06=casadi_sq(a04);
  a07=(a06*a04);
  a08=(a07*a04);
  a09=(a08*a04);
  a10=126.;
  a11=-420.;
  a12=540.;
  a13=-315.;
  a14=70.;
  a15=(a14*a04);
  a15=(a13+a15);
  a15=(a04*a15);
  a15=(a12+a15);
  a15=(a04*a15);
  a15=(a11+a15);
  a15=(a04*a15);
  a15=(a10+a15);
  a09=(a09*a15);
  a15=arg[1]? arg[1][6] : 0;
  a15=(a01-a15);
  a16=arg[1]? arg[1][7] : 0;
  a15=(a15/a16);
  a16=casadi_fmax(a15,a03);
  a16=casadi_fmin(a16,a05);
  a17=casadi_sq(a16);
  a18=(a17*a16);
  a19=(a18*a16);
  a20=(a19*a16);
  a21=(a14*a16);
  a21=(a13+a21);
  a21=(a16*a21);
  a21=(a12+a21);
  a21=(a16*a21);
  a21=(a11+a21);
  a21=(a16*a21);
  a21=(a10+a21);
  a20=(a20*a21);
  a09=(a09-a20);
  a09=(a00*a09);
  a20=arg[1]? arg[1][22] : 0;
  a21=arg[1]? arg[1][21] : 0;
  a21=(a01-a21);
  a21=(a20*a21);
  a22=cos(a21);
  a23=(a09*a22);
  a24=casadi_sq(a23);
  a25=arg[1]? arg[1][19] : 0;
  a26=arg[1]? arg[1][20] : 0;
  a27=arg[1]? arg[1][0] : 0;
  a27=(a01-a27);
  a28=arg[1]? arg[1][1] : 0;
  a27=(a27/a28);
  a28=casadi_fmax(a27,a03);
  a28=casadi_fmin(a28,a05);
  a29=casadi_sq(a28);
  a30=(a29*a28);
  a31=(a30*a28);
  a32=(a31*a28);
  a33=(a14*a28);
  a33=(a13+a33);
  a33=(a28*a33);
  a33=(a12+a33);
  a33=(a28*a33);
  a33=(a11+a33);
  a33=(a28*a33);
  a33=(a10+a33);
  a32=(a32*a33);
  a33=arg[1]? arg[1][9] : 0;
  a33=(a01-a33);
  a34=arg[1]? arg[1][10] : 0;
  a33=(a33/a34);
  a34=casadi_fmax(a33,a03);
  a34=casadi_fmin(a34,a05);
  a35=casadi_sq(a34);
  a36=(a35*a34);
  a37=(a36*a34);
  a38=(a37*a34);
  a39=(a14*a34);
  a39=(a13+a39);
  a39=(a34*a39);
  a39=(a12+a39);
  a39=(a34*a39);
  a39=(a11+a39);
  a39=(a34*a39);
  a39=(a10+a39);
  a38=(a38*a39);
  a32=(a32-a38);
  a32=(a26*a32);
  a25=(a25+a32);
  a32=casadi_sq(a25);
  a24=(a24+a32);
  a21=sin(a21);
  a32=(a09*a21);
  a38=casadi_sq(a32);
  a38=(a24+a38);
  a39=sqrt(a38);
  if (res[0]!=0) res[0][0]=a39;
  a40=5.0000000000000000e-01;
  a41=2.;
  a39=(a41/a39);
  a42=(a40*a39);
  a43=(2.*a23);
  a44=(a03<=a02);
  a02=(a02<=a05);
  a44=(a44&&a02);
  a02=(a44*a00);
  a45=630.;
  a46=-2520.;
  a47=3780.;
  a48=(a45*a04);
  a48=(a46+a48);
  a48=(a04*a48);
  a48=(a47+a48);
  a48=(a04*a48);
  a48=(a46+a48);
  a48=(a04*a48);
  a48=(a45+a48);
  a08=(a08*a48);
  a02=(a02*a08);
  a08=arg[1]? arg[1][5] : 0;
  a02=(a02*a08);
  a48=(a03<=a15);
  a15=(a15<=a05);
  a48=(a48&&a15);
  a15=(a48*a00);
  a49=(a45*a16);
  a49=(a46+a49);
  a49=(a16*a49);
  a49=(a47+a49);
  a49=(a16*a49);
  a49=(a46+a49);
  a49=(a16*a49);
  a49=(a45+a49);
  a19=(a19*a49);
  a15=(a15*a19);
  a19=arg[1]? arg[1][8] : 0;
  a15=(a15*a19);
  a02=(a02-a15);
  a15=(a02*a22);
  a09=(a09*a20);
  a49=(a09*a21);
  a50=(a15-a49);
  a51=(a43*a50);
  a52=(2.*a25);
  a53=arg[1]? arg[1][2] : 0;
  a54=(a53*a26);
  a55=(a03<=a27);
  a27=(a27<=a05);
  a55=(a55&&a27);
  a54=(a54*a55);
  a27=(a45*a28);
  a27=(a46+a27);
  a27=(a28*a27);
  a27=(a47+a27);
  a27=(a28*a27);
  a27=(a46+a27);
  a27=(a28*a27);
  a27=(a45+a27);
  a31=(a31*a27);
  a54=(a54*a31);
  a31=arg[1]? arg[1][11] : 0;
  a27=(a31*a26);
  a56=(a03<=a33);
  a33=(a33<=a05);
  a56=(a56&&a33);
  a27=(a27*a56);
  a33=(a45*a34);
  a33=(a46+a33);
  a33=(a34*a33);
  a33=(a47+a33);
  a33=(a34*a33);
  a33=(a46+a33);
  a33=(a34*a33);
  a33=(a45+a33);
  a37=(a37*a33);
  a27=(a27*a37);
  a54=(a54-a27);
  a27=(a52*a54);
  a51=(a51+a27);
  a27=(a40*a51);
  a37=(a02*a21);
  a09=(a09*a22);
  a37=(a37+a09);
  a09=(a32*a37);
  a09=(a27+a09);
  a33=(a42*a09);
  if (res[0]!=0) res[0][1]=a33;
  a57=casadi_sq(a37);
  a58=(a42*a57);
  a59=casadi_sq(a42);
  a60=(a33*a59);
  a61=(a60*a09);
  a58=(a58-a61);
  a61=2.5000000000000000e-01;
  a61=(a61*a39);
  a62=casadi_sq(a50);
  a63=(2.*a62);
  a64=casadi_sq(a54);
  a65=(2.*a64);
  a63=(a63+a65);
  a65=2520.;
  a66=-12600.;
  a67=22680.;
  a68=-17640.;
  a69=5040.;
  a70=(a69*a04);
  a70=(a68+a70);
  a70=(a04*a70);
  a70=(a67+a70);
  a70=(a04*a70);
  a70=(a66+a70);
  a70=(a04*a70);
  a70=(a65+a70);
  a07=(a07*a70);
  a07=(a00*a07);
  a70=casadi_sq(a44);
  a07=(a07*a70);
  a71=casadi_sq(a08);
  a07=(a07*a71);
  a72=(a69*a16);
  a72=(a68+a72);
  a72=(a16*a72);
  a72=(a67+a72);
  a72=(a16*a72);
  a72=(a66+a72);
  a72=(a16*a72);
  a72=(a65+a72);
  a18=(a18*a72);
  a18=(a00*a18);
  a72=casadi_sq(a48);
  a18=(a18*a72);
  a73=casadi_sq(a19);
  a18=(a18*a73);
  a07=(a07-a18);
  a18=(a07*a22);
  a74=(a20*a37);
  a75=(a18-a74);
  a76=(a02*a20);
  a77=(a76*a21);
  a75=(a75-a77);
  a78=(a43*a75);
  a63=(a63+a78);
  a78=(a69*a28);
  a78=(a68+a78);
  a78=(a28*a78);
  a78=(a67+a78);
  a78=(a28*a78);
  a78=(a66+a78);
  a78=(a28*a78);
  a78=(a65+a78);
  a30=(a30*a78);
  a30=(a26*a30);
  a78=casadi_sq(a53);
  a30=(a30*a78);
  a79=casadi_sq(a55);
  a30=(a30*a79);
  a80=(a69*a34);
  a80=(a68+a80);
  a80=(a34*a80);
  a80=(a67+a80);
  a80=(a34*a80);
  a80=(a66+a80);
  a80=(a34*a80);
  a80=(a65+a80);
  a36=(a36*a80);
  a36=(a26*a36);
  a80=casadi_sq(a31);
  a36=(a36*a80);
  a81=casadi_sq(a56);
  a36=(a36*a81);
  a30=(a30-a36);
  a36=(a52*a30);
  a63=(a63+a36);
  a36=(a61*a63);
  a58=(a58+a36);
  a36=(a42*a32);
  a82=(a07*a21);
  a83=(a20*a50);
  a83=(a82+a83);
  a76=(a76*a22);
  a83=(a83+a76);
  a84=(a36*a83);
  a58=(a58+a84);
  if (res[0]!=0) res[0][2]=a58;
  a84=(a42*a83);
  a85=(a60*a37);
  a84=(a84-a85);
  a84=(a37*a84);
  a85=(a40*a63);
  a86=(a57+a85);
  a87=(a32*a83);
  a86=(a86+a87);
  a86=(a60*a86);
  a87=(a58*a59);
  a88=-2.;
  a33=(a88*a33);
  a89=(a33*a42);
  a90=(a89*a60);
  a87=(a87+a90);
  a90=(a87*a09);
  a86=(a86+a90);
  a84=(a84-a86);
  a86=(a39*a37);
  a90=(a60*a32);
  a86=(a86-a90);
  a86=(a83*a86);
  a84=(a84+a86);
  a86=7560.;
  a90=-50400.;
  a91=113400.;
  a92=-105840.;
  a93=35280.;
  a94=(a93*a04);
  a94=(a92+a94);
  a94=(a04*a94);
  a94=(a91+a94);
  a94=(a04*a94);
  a94=(a90+a94);
  a94=(a04*a94);
  a94=(a86+a94);
  a06=(a06*a94);
  a06=(a00*a06);
  a70=(a70*a44);
  a06=(a06*a70);
  a71=(a71*a08);
  a06=(a06*a71);
  a94=(a93*a16);
  a94=(a92+a94);
  a94=(a16*a94);
  a94=(a91+a94);
  a94=(a16*a94);
  a94=(a90+a94);
  a94=(a16*a94);
  a94=(a86+a94);
  a17=(a17*a94);
  a17=(a00*a17);
  a72=(a72*a48);
  a17=(a17*a72);
  a73=(a73*a19);
  a17=(a17*a73);
  a06=(a06-a17);
  a17=(a06*a22);
  a49=(a49-a15);
  a49=(a20*a49);
  a49=(a49-a82);
  a49=(a49-a76);
  a49=(a20*a49);
  a17=(a17+a49);
  a49=casadi_sq(a20);
  a76=(a02*a49);
  a82=(a76*a22);
  a17=(a17-a82);
  a82=(a88*a07);
  a82=(a82*a20);
  a15=(a82*a21);
  a17=(a17+a15);
  a15=(a43*a17);
  a94=(a93*a28);
  a94=(a92+a94);
  a94=(a28*a94);
  a94=(a91+a94);
  a94=(a28*a94);
  a94=(a90+a94);
  a94=(a28*a94);
  a94=(a86+a94);
  a29=(a29*a94);
  a29=(a26*a29);
  a78=(a78*a53);
  a29=(a29*a78);
  a79=(a79*a55);
  a29=(a29*a79);
  a93=(a93*a34);
  a92=(a92+a93);
  a92=(a34*a92);
  a91=(a91+a92);
  a91=(a34*a91);
  a90=(a90+a91);
  a90=(a34*a90);
  a86=(a86+a90);
  a35=(a35*a86);
  a35=(a26*a35);
  a80=(a80*a31);
  a35=(a35*a80);
  a81=(a81*a56);
  a35=(a35*a81);
  a29=(a29-a35);
  a35=(a52*a29);
  a15=(a15+a35);
  a35=6.;
  a86=(a35*a50);
  a86=(a86*a75);
  a15=(a15+a86);
  a86=(a35*a54);
  a86=(a86*a30);
  a15=(a15+a86);
  a86=(a61*a15);
  a84=(a84+a86);
  a86=(a40*a60);
  a86=(a86*a63);
  a84=(a84-a86);
  a86=(a06*a21);
  a90=(a20*a75);
  a90=(a86+a90);
  a76=(a76*a21);
  a90=(a90-a76);
  a91=(2.*a07);
  a91=(a91*a20);
  a91=(a91*a22);
  a90=(a90+a91);
  a91=(a36*a90);
  a84=(a84+a91);
  if (res[0]!=0) res[0][3]=a84;
  a91=(a42*a90);
  a92=(a87*a37);
  a91=(a91-a92);
  a92=(-a60);
  a92=(2.*a92);
  a93=(a92*a83);
  a91=(a91+a93);
  a91=(a37*a91);
  a93=(a60*a15);
  a94=(a40*a15);
  a95=(a32*a90);
  a95=(a94+a95);
  a96=3.;
  a97=(a96*a37);
  a97=(a97*a83);
  a95=(a95+a97);
  a95=(a60*a95);
  a93=(a93+a95);
  a95=(2.*a57);
  a95=(a63+a95);
  a97=(2.*a32);
  a98=(a97*a83);
  a95=(a95+a98);
  a95=(a87*a95);
  a93=(a93+a95);
  a58=(a88*a58);
  a58=(a58*a42);
  a33=(a33*a60);
  a33=(a58-a33);
  a33=(a60*a33);
  a84=(a84*a59);
  a33=(a33+a84);
  a89=(a89*a87);
  a33=(a33+a89);
  a58=(a58*a60);
  a33=(a33+a58);
  a33=(a33*a09);
  a93=(a93+a33);
  a91=(a91-a93);
  a93=1.5000000000000000e+00;
  a39=(a93*a39);
  a33=(a39*a83);
  a09=(a87*a32);
  a33=(a33-a09);
  a09=4.;
  a09=(a09*a60);
  a09=(a09*a37);
  a33=(a33-a09);
  a33=(a83*a33);
  a91=(a91+a33);
  a92=(a92*a32);
  a39=(a39*a37);
  a92=(a92+a39);
  a92=(a90*a92);
  a91=(a91+a92);
  a92=casadi_sq(a75);
  a92=(a35*a92);
  a39=casadi_sq(a30);
  a35=(a35*a39);
  a92=(a92+a35);
  a35=15120.;
  a39=-151200.;
  a33=453600.;
  a09=-529200.;
  a60=211680.;
  a58=(a60*a04);
  a58=(a09+a58);
  a58=(a04*a58);
  a58=(a33+a58);
  a58=(a04*a58);
  a58=(a39+a58);
  a58=(a04*a58);
  a58=(a35+a58);
  a04=(a04*a58);
  a04=(a00*a04);
  a70=(a70*a44);
  a04=(a04*a70);
  a71=(a71*a08);
  a04=(a04*a71);
  a71=(a60*a16);
  a71=(a09+a71);
  a71=(a16*a71);
  a71=(a33+a71);
  a71=(a16*a71);
  a71=(a39+a71);
  a71=(a16*a71);
  a71=(a35+a71);
  a16=(a16*a71);
  a00=(a00*a16);
  a72=(a72*a48);
  a00=(a00*a72);
  a73=(a73*a19);
  a00=(a00*a73);
  a04=(a04-a00);
  a00=(a04*a22);
  a74=(a74-a18);
  a74=(a74+a77);
  a74=(a20*a74);
  a74=(a74-a86);
  a74=(a74+a76);
  a82=(a82*a22);
  a74=(a74+a82);
  a74=(a20*a74);
  a00=(a00+a74);
  a74=(a49*a20);
  a02=(a02*a74);
  a74=(a02*a21);
  a00=(a00+a74);
  a74=-3.;
  a07=(a74*a07);
  a07=(a07*a49);
  a49=(a07*a22);
  a00=(a00+a49);
  a74=(a74*a06);
  a74=(a74*a20);
  a74=(a74*a21);
  a00=(a00+a74);
  a74=(a43*a00);
  a92=(a92+a74);
  a74=(a60*a28);
  a74=(a09+a74);
  a74=(a28*a74);
  a74=(a33+a74);
  a74=(a28*a74);
  a74=(a39+a74);
  a74=(a28*a74);
  a74=(a35+a74);
  a28=(a28*a74);
  a28=(a26*a28);
  a78=(a78*a53);
  a28=(a28*a78);
  a79=(a79*a55);
  a28=(a28*a79);
  a60=(a60*a34);
  a09=(a09+a60);
  a09=(a34*a09);
  a33=(a33+a09);
  a33=(a34*a33);
  a39=(a39+a33);
  a39=(a34*a39);
  a35=(a35+a39);
  a34=(a34*a35);
  a26=(a26*a34);
  a80=(a80*a31);
  a26=(a26*a80);
  a81=(a81*a56);
  a26=(a26*a81);
  a28=(a28-a26);
  a52=(a52*a28);
  a92=(a92+a52);
  a52=8.;
  a26=(a52*a50);
  a26=(a26*a17);
  a92=(a92+a26);
  a52=(a52*a54);
  a52=(a52*a29);
  a92=(a92+a52);
  a61=(a61*a92);
  a91=(a91+a61);
  a87=(a40*a87);
  a87=(a87*a63);
  a91=(a91-a87);
  a04=(a04*a21);
  a87=(a20*a17);
  a04=(a04+a87);
  a02=(a02*a22);
  a04=(a04-a02);
  a07=(a07*a21);
  a04=(a04+a07);
  a96=(a96*a06);
  a96=(a96*a20);
  a96=(a96*a22);
  a04=(a04+a96);
  a36=(a36*a04);
  a91=(a91+a36);
  if (res[0]!=0) res[0][4]=a91;
  a91=atan2(a25,a23);
  if (res[1]!=0) res[1][0]=a91;
  a91=(a41/a24);
  a36=(a40*a91);
  a96=(a23*a54);
  a22=(a50*a25);
  a96=(a96-a22);
  a22=(a36*a96);
  if (res[1]!=0) res[1][1]=a22;
  a22=(a36*a23);
  a20=(a22*a30);
  a06=casadi_sq(a36);
  a07=(a06*a51);
  a21=(a07*a96);
  a20=(a20-a21);
  a21=(a36*a75);
  a02=(a21*a25);
  a20=(a20-a02);
  if (res[1]!=0) res[1][2]=a20;
  a20=(a88*a06);
  a02=(a20*a62);
  a20=(a20*a64);
  a02=(a02+a20);
  a20=(a91*a07);
  a20=(a20*a51);
  a02=(a02+a20);
  a20=(a88*a23);
  a87=(a20*a75);
  a87=(a87*a06);
  a02=(a02+a87);
  a87=(a88*a25);
  a61=(a87*a30);
  a61=(a61*a06);
  a02=(a02+a61);
  a61=(a02*a96);
  a52=(a23*a30);
  a26=(a75*a25);
  a52=(a52-a26);
  a52=(a07*a52);
  a61=(a61-a52);
  a52=(a36*a30);
  a26=(a07*a54);
  a26=(a52-a26);
  a26=(a50*a26);
  a61=(a61+a26);
  a26=(a07*a50);
  a26=(a26-a21);
  a26=(a54*a26);
  a61=(a61+a26);
  a26=(a22*a29);
  a61=(a61+a26);
  a26=(a07*a23);
  a26=(a26*a30);
  a61=(a61-a26);
  a26=(a36*a17);
  a81=(a26*a25);
  a61=(a61-a81);
  a81=(a07*a75);
  a81=(a81*a25);
  a61=(a61+a81);
  if (res[1]!=0) res[1][3]=a61;
  a61=(a88*a75);
  a81=(a61*a25);
  a43=(a43*a30);
  a81=(a81+a43);
  a81=(a02*a81);
  a43=(a23*a29);
  a56=(a50*a30);
  a43=(a43+a56);
  a56=(a75*a54);
  a43=(a43-a56);
  a56=(a17*a25);
  a43=(a43-a56);
  a43=(a07*a43);
  a81=(a81-a43);
  a61=(a61*a06);
  a43=(a88*a91);
  a56=(a43*a07);
  a80=(a56*a50);
  a61=(a61-a80);
  a61=(a50*a61);
  a62=(a43*a62);
  a64=(a43*a64);
  a62=(a62+a64);
  a64=(a88*a07);
  a80=(a64*a51);
  a62=(a62-a80);
  a80=(a43*a23);
  a80=(a80*a75);
  a62=(a62+a80);
  a43=(a43*a25);
  a43=(a43*a30);
  a62=(a62+a43);
  a62=(a07*a62);
  a61=(a61-a62);
  a62=-4.;
  a43=(a62*a50);
  a43=(a43*a06);
  a80=(a56*a23);
  a43=(a43-a80);
  a43=(a75*a43);
  a61=(a61+a43);
  a43=(a88*a30);
  a43=(a43*a06);
  a80=(a56*a54);
  a43=(a43-a80);
  a43=(a54*a43);
  a61=(a61+a43);
  a43=(a62*a54);
  a43=(a43*a06);
  a56=(a56*a25);
  a43=(a43-a56);
  a43=(a30*a43);
  a61=(a61+a43);
  a91=(a91*a02);
  a91=(a91*a51);
  a61=(a61-a91);
  a20=(a20*a17);
  a20=(a20*a06);
  a61=(a61+a20);
  a87=(a87*a29);
  a87=(a87*a06);
  a61=(a61+a87);
  a61=(a61*a96);
  a81=(a81+a61);
  a61=(a36*a29);
  a96=(a02*a54);
  a61=(a61+a96);
  a07=(-a07);
  a07=(2.*a07);
  a96=(a07*a30);
  a61=(a61+a96);
  a61=(a50*a61);
  a81=(a81+a61);
  a61=(a02*a25);
  a52=(a52-a61);
  a52=(a75*a52);
  a81=(a81+a52);
  a52=(a36*a54);
  a61=(a64*a25);
  a52=(a52+a61);
  a17=(a17*a52);
  a81=(a81-a17);
  a17=(a02*a50);
  a26=(a26+a17);
  a64=(a64*a75);
  a26=(a26+a64);
  a54=(a54*a26);
  a81=(a81-a54);
  a02=(a02*a23);
  a02=(a02-a21);
  a30=(a30*a02);
  a81=(a81+a30);
  a50=(a36*a50);
  a07=(a07*a23);
  a50=(a50+a07);
  a29=(a29*a50);
  a81=(a81+a29);
  a22=(a22*a28);
  a81=(a81+a22);
  a36=(a36*a00);
  a36=(a36*a25);
  a81=(a81-a36);
  if (res[1]!=0) res[1][4]=a81;
  a81=(-a32);
  a24=sqrt(a24);
  a81=atan2(a81,a24);
  if (res[2]!=0) res[2][0]=a81;
  a38=(a41/a38);
  a81=(a40*a38);
  a41=(a41/a24);
  a41=(a40*a41);
  a36=(a27*a41);
  a25=(a36*a32);
  a00=(a24*a37);
  a25=(a25-a00);
  a00=(a81*a25);
  if (res[2]!=0) res[2][1]=a00;
  a85=(a85*a41);
  a00=casadi_sq(a41);
  a22=(a36*a00);
  a28=(a27*a22);
  a85=(a85-a28);
  a28=(a81*a85);
  a29=(a28*a32);
  a50=casadi_sq(a81);
  a07=(2.*a24);
  a07=(a07*a36);
  a97=(a97*a37);
  a07=(a07+a97);
  a97=(a50*a07);
  a23=(a97*a25);
  a29=(a29-a23);
  a23=(a81*a24);
  a30=(a23*a83);
  a29=(a29-a30);
  if (res[2]!=0) res[2][2]=a29;
  a29=(a88*a50);
  a30=casadi_sq(a36);
  a02=(a29*a30);
  a29=(a29*a57);
  a02=(a02+a29);
  a29=(a38*a97);
  a29=(a29*a07);
  a02=(a02+a29);
  a29=(a88*a24);
  a21=(a29*a85);
  a21=(a21*a50);
  a02=(a02+a21);
  a21=(a88*a32);
  a54=(a21*a83);
  a54=(a54*a50);
  a02=(a02+a54);
  a54=(a02*a25);
  a26=(a85*a32);
  a64=(a24*a83);
  a26=(a26-a64);
  a26=(a97*a26);
  a54=(a54-a26);
  a26=(a97*a37);
  a64=(a81*a83);
  a26=(a26-a64);
  a26=(a36*a26);
  a54=(a54+a26);
  a26=(a97*a36);
  a26=(a28-a26);
  a26=(a37*a26);
  a54=(a54+a26);
  a94=(a94*a41);
  a26=(a63*a22);
  a75=(a85*a00);
  a17=(a88*a36);
  a52=(a17*a41);
  a61=(a52*a22);
  a75=(a75+a61);
  a61=(a27*a75);
  a26=(a26+a61);
  a94=(a94-a26);
  a26=(a81*a94);
  a61=(a26*a32);
  a54=(a54+a61);
  a61=(a97*a85);
  a61=(a61*a32);
  a54=(a54-a61);
  a61=(a23*a90);
  a54=(a54-a61);
  a61=(a97*a24);
  a61=(a61*a83);
  a54=(a54+a61);
  if (res[2]!=0) res[2][3]=a54;
  a54=(a29*a83);
  a61=(2.*a85);
  a61=(a61*a32);
  a54=(a54+a61);
  a54=(a02*a54);
  a61=(a85*a37);
  a96=(a94*a32);
  a61=(a61+a96);
  a96=(a24*a90);
  a61=(a61-a96);
  a96=(a36*a83);
  a61=(a61-a96);
  a61=(a97*a61);
  a54=(a54-a61);
  a61=(a88*a85);
  a96=(a61*a50);
  a87=(a88*a38);
  a06=(a87*a97);
  a20=(a06*a36);
  a96=(a96-a20);
  a96=(a36*a96);
  a30=(a87*a30);
  a57=(a87*a57);
  a30=(a30+a57);
  a57=(a88*a97);
  a20=(a57*a07);
  a30=(a30-a20);
  a20=(a87*a24);
  a20=(a20*a85);
  a30=(a30+a20);
  a87=(a87*a32);
  a87=(a87*a83);
  a30=(a30+a87);
  a30=(a97*a30);
  a96=(a96-a30);
  a30=(a62*a36);
  a30=(a30*a50);
  a87=(a06*a24);
  a30=(a30-a87);
  a30=(a85*a30);
  a96=(a96+a30);
  a88=(a88*a83);
  a88=(a88*a50);
  a30=(a06*a37);
  a88=(a88-a30);
  a88=(a37*a88);
  a96=(a96+a88);
  a62=(a62*a37);
  a62=(a62*a50);
  a06=(a06*a32);
  a62=(a62-a06);
  a62=(a83*a62);
  a96=(a96+a62);
  a38=(a38*a02);
  a38=(a38*a07);
  a96=(a96-a38);
  a29=(a29*a94);
  a29=(a29*a50);
  a96=(a96+a29);
  a21=(a21*a90);
  a21=(a21*a50);
  a96=(a96+a21);
  a96=(a96*a25);
  a54=(a54+a96);
  a96=(a81*a90);
  a25=(a02*a37);
  a96=(a96+a25);
  a25=(a57*a83);
  a96=(a96+a25);
  a96=(a36*a96);
  a54=(a54-a96);
  a96=(a02*a32);
  a96=(a96-a64);
  a96=(a85*a96);
  a54=(a54+a96);
  a96=(a81*a37);
  a97=(-a97);
  a97=(2.*a97);
  a64=(a97*a32);
  a96=(a96+a64);
  a96=(a94*a96);
  a54=(a54+a96);
  a96=(a02*a36);
  a26=(a26+a96);
  a97=(a97*a85);
  a26=(a26+a97);
  a37=(a37*a26);
  a54=(a54+a37);
  a02=(a02*a24);
  a28=(a28-a02);
  a83=(a83*a28);
  a54=(a54+a83);
  a36=(a81*a36);
  a57=(a57*a24);
  a36=(a36+a57);
  a90=(a90*a36);
  a54=(a54-a90);
  a40=(a40*a92);
  a40=(a40*a41);
  a61=(a61*a41);
  a17=(a17*a22);
  a17=(a61-a17);
  a17=(a22*a17);
  a94=(a94*a00);
  a17=(a17+a94);
  a52=(a52*a75);
  a17=(a17+a52);
  a61=(a61*a22);
  a17=(a17+a61);
  a27=(a27*a17);
  a40=(a40-a27);
  a63=(a93*a63);
  a63=(a63*a75);
  a40=(a40-a63);
  a93=(a93*a15);
  a93=(a93*a22);
  a40=(a40-a93);
  a81=(a81*a40);
  a81=(a81*a32);
  a54=(a54+a81);
  a23=(a23*a04);
  a54=(a54-a23);
  if (res[2]!=0) res[2][4]=a54;
  a54=arg[1]? arg[1][23] : 0;
  a23=arg[1]? arg[1][24] : 0;
  a04=arg[1]? arg[1][12] : 0;
  a04=(a01-a04);
  a81=arg[1]? arg[1][13] : 0;
  a04=(a04/a81);
  a81=casadi_fmax(a04,a03);
  a81=casadi_fmin(a81,a05);
  a32=casadi_sq(a81);
  a32=(a32*a81);
  a40=(a32*a81);
  a93=(a40*a81);
  a22=(a14*a81);
  a22=(a13+a22);
  a22=(a81*a22);
  a22=(a12+a22);
  a22=(a81*a22);
  a22=(a11+a22);
  a22=(a81*a22);
  a22=(a10+a22);
  a93=(a93*a22);
  a22=arg[1]? arg[1][15] : 0;
  a01=(a01-a22);
  a22=arg[1]? arg[1][16] : 0;
  a01=(a01/a22);
  a22=casadi_fmax(a01,a03);
  a22=casadi_fmin(a22,a05);
  a15=casadi_sq(a22);
  a15=(a15*a22);
  a63=(a15*a22);
  a75=(a63*a22);
  a14=(a14*a22);
  a13=(a13+a14);
  a13=(a22*a13);
  a12=(a12+a13);
  a12=(a22*a12);
  a11=(a11+a12);
  a11=(a22*a11);
  a10=(a10+a11);
  a75=(a75*a10);
  a93=(a93-a75);
  a93=(a23*a93);
  a54=(a54+a93);
  if (res[3]!=0) res[3][0]=a54;
  a54=(a03<=a04);
  a04=(a04<=a05);
  a54=(a54&&a04);
  a04=(a23*a54);
  a93=(a45*a81);
  a93=(a46+a93);
  a93=(a81*a93);
  a93=(a47+a93);
  a93=(a81*a93);
  a93=(a46+a93);
  a93=(a81*a93);
  a93=(a45+a93);
  a40=(a40*a93);
  a04=(a04*a40);
  a40=arg[1]? arg[1][14] : 0;
  a04=(a04*a40);
  a93=arg[1]? arg[1][17] : 0;
  a75=(a93*a23);
  a03=(a03<=a01);
  a01=(a01<=a05);
  a03=(a03&&a01);
  a75=(a75*a03);
  a01=(a45*a22);
  a01=(a46+a01);
  a01=(a22*a01);
  a47=(a47+a01);
  a47=(a22*a47);
  a46=(a46+a47);
  a46=(a22*a46);
  a45=(a45+a46);
  a63=(a63*a45);
  a75=(a75*a63);
  a04=(a04-a75);
  if (res[3]!=0) res[3][1]=a04;
  a04=(a69*a81);
  a04=(a68+a04);
  a04=(a81*a04);
  a04=(a67+a04);
  a04=(a81*a04);
  a04=(a66+a04);
  a81=(a81*a04);
  a81=(a65+a81);
  a32=(a32*a81);
  a32=(a23*a32);
  a54=casadi_sq(a54);
  a32=(a32*a54);
  a40=casadi_sq(a40);
  a32=(a32*a40);
  a69=(a69*a22);
  a68=(a68+a69);
  a68=(a22*a68);
  a67=(a67+a68);
  a67=(a22*a67);
  a66=(a66+a67);
  a22=(a22*a66);
  a65=(a65+a22);
  a15=(a15*a65);
  a23=(a23*a15);
  a93=casadi_sq(a93);
  a23=(a23*a93);
  a03=casadi_sq(a03);
  a23=(a23*a03);
  a32=(a32-a23);
  if (res[3]!=0) res[3][2]=a32;
  return 0;
}

CASADI_SYMBOL_EXPORT int plan_task(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f8(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int plan_task_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void plan_task_release(int mem) {
}

CASADI_SYMBOL_EXPORT void plan_task_incref(void) {
}

CASADI_SYMBOL_EXPORT void plan_task_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int plan_task_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int plan_task_n_out(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_real plan_task_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* plan_task_name_in(casadi_int i) {
  switch (i) {
    case 0: return "t";
    case 1: return "plan_task";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* plan_task_name_out(casadi_int i) {
  switch (i) {
    case 0: return "yd_l";
    case 1: return "yd_phi";
    case 2: return "yd_delta";
    case 3: return "yd_f_L";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* plan_task_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s8;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* plan_task_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s7;
    case 1: return casadi_s7;
    case 2: return casadi_s7;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int plan_task_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 4;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int plan_task_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 4*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


