/*
 * GENERATED FILE - DO NOT EDIT BY HAND.
 * Written by `make generate` (python -m derive.generate) from the CasADi expressions in derive/,
 * with CasADi 3.8.2. Edit derive/ and rerun `make generate`; `make check-generated` verifies.
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) glider_observer_ ## ID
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
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
#define casadi_s5 CASADI_PREFIX(s5)
#define casadi_s6 CASADI_PREFIX(s6)
#define casadi_sign CASADI_PREFIX(sign)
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

casadi_real casadi_sign(casadi_real x) { return x<0 ? -1 : x>0 ? 1 : x;}

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void glider_observer_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int glider_observer_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int glider_observer_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {9, 1, 1};
static const casadi_int casadi_s2[3] = {3, 1, 1};
static const casadi_int casadi_s3[3] = {33, 1, 1};
static const casadi_int casadi_s4[3] = {1, 1, 1};
static const casadi_int casadi_s5[3] = {12, 1, 1};
static const casadi_int casadi_s6[3] = {3, 3, 1};

/* glider_observer_rhs:(z_hat[6],y[9],u[3],p[33],obs_gains[3])->(z_hat_dot[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36;
  a00=arg[1]? arg[1][5] : 0;
  a01=cos(a00);
  a02=arg[1]? arg[1][4] : 0;
  a03=cos(a02);
  a04=(a01*a03);
  a05=arg[0]? arg[0][3] : 0;
  a06=(a04*a05);
  a02=sin(a02);
  a07=(a01*a02);
  a08=arg[1]? arg[1][3] : 0;
  a09=sin(a08);
  a10=(a07*a09);
  a00=sin(a00);
  a08=cos(a08);
  a11=(a00*a08);
  a10=(a10-a11);
  a11=arg[0]? arg[0][4] : 0;
  a12=(a10*a11);
  a06=(a06+a12);
  a12=(a00*a09);
  a07=(a07*a08);
  a12=(a12+a07);
  a07=arg[0]? arg[0][5] : 0;
  a13=(a12*a07);
  a06=(a06+a13);
  a13=arg[4]? arg[4][0] : 0;
  a14=0.;
  a15=arg[4]? arg[4][2] : 0;
  a14=(a14<a15);
  a16=arg[1]? arg[1][0] : 0;
  a17=arg[0]? arg[0][0] : 0;
  a16=(a16-a17);
  a15=(a14?a15:0);
  a17=(!a14);
  a18=1.;
  a19=(a17?a18:0);
  a15=(a15+a19);
  a19=(a16/a15);
  a20=-1.;
  a19=casadi_fmax(a19,a20);
  a19=casadi_fmin(a19,a18);
  a19=(a14?a19:0);
  a16=casadi_sign(a16);
  a16=(a17?a16:0);
  a19=(a19+a16);
  a16=(a13*a19);
  a06=(a06+a16);
  if (res[0]!=0) res[0][0]=a06;
  a06=(a00*a03);
  a16=(a06*a05);
  a21=(a01*a08);
  a00=(a00*a02);
  a22=(a00*a09);
  a21=(a21+a22);
  a22=(a21*a11);
  a16=(a16+a22);
  a00=(a00*a08);
  a01=(a01*a09);
  a00=(a00-a01);
  a01=(a00*a07);
  a16=(a16+a01);
  a01=arg[1]? arg[1][1] : 0;
  a22=arg[0]? arg[0][1] : 0;
  a01=(a01-a22);
  a22=(a01/a15);
  a22=casadi_fmax(a22,a20);
  a22=casadi_fmin(a22,a18);
  a22=(a14?a22:0);
  a01=casadi_sign(a01);
  a01=(a17?a01:0);
  a22=(a22+a01);
  a01=(a13*a22);
  a16=(a16+a01);
  if (res[0]!=0) res[0][1]=a16;
  a16=(a03*a09);
  a01=(a16*a11);
  a23=(a02*a05);
  a01=(a01-a23);
  a23=(a03*a08);
  a24=(a23*a07);
  a01=(a01+a24);
  a24=arg[1]? arg[1][2] : 0;
  a25=arg[0]? arg[0][2] : 0;
  a24=(a24-a25);
  a15=(a24/a15);
  a15=casadi_fmax(a15,a20);
  a15=casadi_fmin(a15,a18);
  a14=(a14?a15:0);
  a24=casadi_sign(a24);
  a17=(a17?a24:0);
  a14=(a14+a17);
  a13=(a13*a14);
  a01=(a01+a13);
  if (res[0]!=0) res[0][2]=a01;
  a01=arg[3]? arg[3][4] : 0;
  a13=(a01*a11);
  a17=arg[1]? arg[1][8] : 0;
  a24=(a13*a17);
  a15=arg[3]? arg[3][5] : 0;
  a18=(a15*a07);
  a20=arg[1]? arg[1][7] : 0;
  a25=(a18*a20);
  a24=(a24-a25);
  a25=arg[2]? arg[2][0] : 0;
  a26=arg[3]? arg[3][1] : 0;
  a25=(a25*a26);
  a26=(a25*a02);
  a24=(a24-a26);
  a26=9.9999999999999992e-25;
  a27=casadi_sq(a05);
  a28=casadi_sq(a07);
  a29=(a27+a28);
  a29=(a26<a29);
  a07=atan2(a07,a05);
  a30=(a29?a07:0);
  a31=sin(a30);
  a32=5.0000000000000000e-01;
  a33=arg[3]? arg[3][0] : 0;
  a32=(a32*a33);
  a33=casadi_sq(a11);
  a27=(a27+a33);
  a27=(a27+a28);
  a32=(a32*a27);
  a28=arg[3]? arg[3][2] : 0;
  a32=(a32*a28);
  a28=arg[3]? arg[3][15] : 0;
  a33=arg[3]? arg[3][16] : 0;
  a33=(a33*a07);
  a33=(a29?a33:0);
  a28=(a28+a33);
  a28=(a32*a28);
  a33=(a31*a28);
  a30=cos(a30);
  a27=(a27+a26);
  a27=sqrt(a27);
  a11=(a11/a27);
  a11=asin(a11);
  a27=cos(a11);
  a26=(a30*a27);
  a34=arg[3]? arg[3][12] : 0;
  a35=arg[3]? arg[3][13] : 0;
  a07=casadi_sq(a07);
  a35=(a35*a07);
  a35=(a29?a35:0);
  a29=(a29?a35:0);
  a34=(a34+a29);
  a29=arg[3]? arg[3][14] : 0;
  a35=arg[2]? arg[2][2] : 0;
  a07=casadi_sq(a35);
  a29=(a29*a07);
  a34=(a34+a29);
  a34=(a32*a34);
  a26=(a26*a34);
  a29=sin(a11);
  a07=(a30*a29);
  a36=arg[3]? arg[3][17] : 0;
  a36=(a36*a11);
  a11=arg[3]? arg[3][18] : 0;
  a11=(a11*a35);
  a36=(a36+a11);
  a32=(a32*a36);
  a07=(a07*a32);
  a26=(a26+a07);
  a33=(a33-a26);
  a24=(a24+a33);
  a33=arg[3]? arg[3][3] : 0;
  a24=(a24/a33);
  a26=arg[4]? arg[4][1] : 0;
  a19=(a26*a19);
  a04=(a04*a19);
  a22=(a26*a22);
  a06=(a06*a22);
  a04=(a04+a06);
  a26=(a26*a14);
  a02=(a02*a26);
  a04=(a04-a02);
  a24=(a24+a04);
  if (res[0]!=0) res[0][3]=a24;
  a24=arg[1]? arg[1][6] : 0;
  a18=(a18*a24);
  a33=(a33*a05);
  a17=(a33*a17);
  a18=(a18-a17);
  a09=(a09*a03);
  a09=(a25*a09);
  a18=(a18+a09);
  a09=(a27*a32);
  a17=(a29*a34);
  a09=(a09-a17);
  a18=(a18+a09);
  a18=(a18/a01);
  a10=(a10*a19);
  a21=(a21*a22);
  a10=(a10+a21);
  a16=(a16*a26);
  a10=(a10+a16);
  a18=(a18+a10);
  if (res[0]!=0) res[0][4]=a18;
  a33=(a33*a20);
  a13=(a13*a24);
  a33=(a33-a13);
  a08=(a08*a03);
  a25=(a25*a08);
  a33=(a33+a25);
  a27=(a31*a27);
  a27=(a27*a34);
  a31=(a31*a29);
  a31=(a31*a32);
  a27=(a27+a31);
  a30=(a30*a28);
  a27=(a27+a30);
  a33=(a33-a27);
  a33=(a33/a15);
  a12=(a12*a19);
  a00=(a00*a22);
  a12=(a12+a00);
  a23=(a23*a26);
  a12=(a12+a23);
  a33=(a33+a12);
  if (res[0]!=0) res[0][5]=a33;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_rhs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int glider_observer_rhs_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void glider_observer_rhs_release(int mem) {
}

CASADI_SYMBOL_EXPORT void glider_observer_rhs_incref(void) {
}

CASADI_SYMBOL_EXPORT void glider_observer_rhs_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_rhs_n_in(void) { return 5;}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_rhs_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real glider_observer_rhs_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_rhs_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z_hat";
    case 1: return "y";
    case 2: return "u";
    case 3: return "p";
    case 4: return "obs_gains";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_rhs_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_hat_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_rhs_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_rhs_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int glider_observer_rhs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_rhs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 5*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* glider_observer_step:(z_hat[6],y[9],u[3],p[33],obs_gains[3],h)->(z_hat_next[6]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80;
  a00=arg[0]? arg[0][0] : 0;
  a01=arg[5]? arg[5][0] : 0;
  a02=6.;
  a02=(a01/a02);
  a03=arg[1]? arg[1][5] : 0;
  a04=cos(a03);
  a05=arg[1]? arg[1][4] : 0;
  a06=cos(a05);
  a07=(a04*a06);
  a08=arg[0]? arg[0][3] : 0;
  a09=(a07*a08);
  a05=sin(a05);
  a10=(a04*a05);
  a11=arg[1]? arg[1][3] : 0;
  a12=sin(a11);
  a13=(a10*a12);
  a03=sin(a03);
  a11=cos(a11);
  a14=(a03*a11);
  a13=(a13-a14);
  a14=arg[0]? arg[0][4] : 0;
  a15=(a13*a14);
  a09=(a09+a15);
  a15=(a03*a12);
  a10=(a10*a11);
  a15=(a15+a10);
  a10=arg[0]? arg[0][5] : 0;
  a16=(a15*a10);
  a09=(a09+a16);
  a16=arg[4]? arg[4][0] : 0;
  a17=0.;
  a18=arg[4]? arg[4][2] : 0;
  a17=(a17<a18);
  a19=arg[1]? arg[1][0] : 0;
  a20=(a19-a00);
  a18=(a17?a18:0);
  a21=(!a17);
  a22=1.;
  a23=(a21?a22:0);
  a18=(a18+a23);
  a23=(a20/a18);
  a24=-1.;
  a23=casadi_fmax(a23,a24);
  a23=casadi_fmin(a23,a22);
  a23=(a17?a23:0);
  a20=casadi_sign(a20);
  a20=(a21?a20:0);
  a23=(a23+a20);
  a20=(a16*a23);
  a09=(a09+a20);
  a20=5.0000000000000000e-01;
  a25=(a20*a01);
  a26=arg[3]? arg[3][4] : 0;
  a27=(a26*a14);
  a28=arg[1]? arg[1][8] : 0;
  a29=(a27*a28);
  a30=arg[3]? arg[3][5] : 0;
  a31=(a30*a10);
  a32=arg[1]? arg[1][7] : 0;
  a33=(a31*a32);
  a29=(a29-a33);
  a33=arg[2]? arg[2][0] : 0;
  a34=arg[3]? arg[3][1] : 0;
  a33=(a33*a34);
  a34=(a33*a05);
  a29=(a29-a34);
  a35=9.9999999999999992e-25;
  a36=casadi_sq(a08);
  a37=casadi_sq(a10);
  a38=(a36+a37);
  a38=(a35<a38);
  a39=atan2(a10,a08);
  a40=(a38?a39:0);
  a41=sin(a40);
  a42=arg[3]? arg[3][0] : 0;
  a20=(a20*a42);
  a42=casadi_sq(a14);
  a36=(a36+a42);
  a36=(a36+a37);
  a37=(a20*a36);
  a42=arg[3]? arg[3][2] : 0;
  a37=(a37*a42);
  a43=arg[3]? arg[3][15] : 0;
  a44=arg[3]? arg[3][16] : 0;
  a45=(a44*a39);
  a45=(a38?a45:0);
  a45=(a43+a45);
  a45=(a37*a45);
  a46=(a41*a45);
  a40=cos(a40);
  a36=(a36+a35);
  a36=sqrt(a36);
  a36=(a14/a36);
  a36=asin(a36);
  a47=cos(a36);
  a48=(a40*a47);
  a49=arg[3]? arg[3][12] : 0;
  a50=arg[3]? arg[3][13] : 0;
  a39=casadi_sq(a39);
  a39=(a50*a39);
  a39=(a38?a39:0);
  a38=(a38?a39:0);
  a38=(a49+a38);
  a39=arg[3]? arg[3][14] : 0;
  a51=arg[2]? arg[2][2] : 0;
  a52=casadi_sq(a51);
  a39=(a39*a52);
  a38=(a38+a39);
  a38=(a37*a38);
  a48=(a48*a38);
  a52=sin(a36);
  a53=(a40*a52);
  a54=arg[3]? arg[3][17] : 0;
  a36=(a54*a36);
  a55=arg[3]? arg[3][18] : 0;
  a55=(a55*a51);
  a36=(a36+a55);
  a37=(a37*a36);
  a53=(a53*a37);
  a48=(a48+a53);
  a46=(a46-a48);
  a29=(a29+a46);
  a46=arg[3]? arg[3][3] : 0;
  a29=(a29/a46);
  a48=arg[4]? arg[4][1] : 0;
  a23=(a48*a23);
  a53=(a07*a23);
  a36=(a03*a06);
  a51=arg[1]? arg[1][1] : 0;
  a56=arg[0]? arg[0][1] : 0;
  a57=(a51-a56);
  a58=(a57/a18);
  a58=casadi_fmax(a58,a24);
  a58=casadi_fmin(a58,a22);
  a58=(a17?a58:0);
  a57=casadi_sign(a57);
  a57=(a21?a57:0);
  a58=(a58+a57);
  a57=(a48*a58);
  a59=(a36*a57);
  a53=(a53+a59);
  a59=arg[1]? arg[1][2] : 0;
  a60=arg[0]? arg[0][2] : 0;
  a61=(a59-a60);
  a62=(a61/a18);
  a62=casadi_fmax(a62,a24);
  a62=casadi_fmin(a62,a22);
  a62=(a17?a62:0);
  a61=casadi_sign(a61);
  a61=(a21?a61:0);
  a62=(a62+a61);
  a61=(a48*a62);
  a63=(a05*a61);
  a53=(a53-a63);
  a29=(a29+a53);
  a53=(a25*a29);
  a53=(a08+a53);
  a63=(a07*a53);
  a64=arg[1]? arg[1][6] : 0;
  a31=(a31*a64);
  a65=(a46*a08);
  a66=(a65*a28);
  a31=(a31-a66);
  a66=(a12*a06);
  a66=(a33*a66);
  a31=(a31+a66);
  a67=(a47*a37);
  a68=(a52*a38);
  a67=(a67-a68);
  a31=(a31+a67);
  a31=(a31/a26);
  a67=(a13*a23);
  a68=(a04*a11);
  a03=(a03*a05);
  a69=(a03*a12);
  a68=(a68+a69);
  a69=(a68*a57);
  a67=(a67+a69);
  a69=(a06*a12);
  a70=(a69*a61);
  a67=(a67+a70);
  a31=(a31+a67);
  a67=(a25*a31);
  a67=(a14+a67);
  a70=(a13*a67);
  a63=(a63+a70);
  a65=(a65*a32);
  a27=(a27*a64);
  a65=(a65-a27);
  a27=(a11*a06);
  a33=(a33*a27);
  a65=(a65+a33);
  a47=(a41*a47);
  a47=(a47*a38);
  a41=(a41*a52);
  a41=(a41*a37);
  a47=(a47+a41);
  a40=(a40*a45);
  a47=(a47+a40);
  a65=(a65-a47);
  a65=(a65/a30);
  a23=(a15*a23);
  a03=(a03*a11);
  a04=(a04*a12);
  a03=(a03-a04);
  a57=(a03*a57);
  a23=(a23+a57);
  a06=(a06*a11);
  a61=(a06*a61);
  a23=(a23+a61);
  a65=(a65+a23);
  a23=(a25*a65);
  a23=(a10+a23);
  a61=(a15*a23);
  a63=(a63+a61);
  a61=(a25*a09);
  a61=(a00+a61);
  a61=(a19-a61);
  a11=(a61/a18);
  a11=casadi_fmax(a11,a24);
  a11=casadi_fmin(a11,a22);
  a11=(a17?a11:0);
  a61=casadi_sign(a61);
  a61=(a21?a61:0);
  a11=(a11+a61);
  a61=(a16*a11);
  a63=(a63+a61);
  a61=(2.*a63);
  a09=(a09+a61);
  a61=(a26*a67);
  a57=(a61*a28);
  a04=(a30*a23);
  a12=(a04*a32);
  a57=(a57-a12);
  a57=(a57-a34);
  a12=casadi_sq(a53);
  a47=casadi_sq(a23);
  a40=(a12+a47);
  a40=(a35<a40);
  a45=atan2(a23,a53);
  a41=(a40?a45:0);
  a37=sin(a41);
  a52=casadi_sq(a67);
  a12=(a12+a52);
  a12=(a12+a47);
  a47=(a20*a12);
  a47=(a47*a42);
  a52=(a44*a45);
  a52=(a40?a52:0);
  a52=(a43+a52);
  a52=(a47*a52);
  a38=(a37*a52);
  a41=cos(a41);
  a12=(a12+a35);
  a12=sqrt(a12);
  a12=(a67/a12);
  a12=asin(a12);
  a27=cos(a12);
  a70=(a41*a27);
  a45=casadi_sq(a45);
  a45=(a50*a45);
  a45=(a40?a45:0);
  a40=(a40?a45:0);
  a40=(a49+a40);
  a40=(a40+a39);
  a40=(a47*a40);
  a70=(a70*a40);
  a45=sin(a12);
  a71=(a41*a45);
  a12=(a54*a12);
  a12=(a12+a55);
  a47=(a47*a12);
  a71=(a71*a47);
  a70=(a70+a71);
  a38=(a38-a70);
  a57=(a57+a38);
  a57=(a57/a46);
  a11=(a48*a11);
  a38=(a07*a11);
  a70=(a36*a08);
  a71=(a68*a14);
  a70=(a70+a71);
  a71=(a03*a10);
  a70=(a70+a71);
  a58=(a16*a58);
  a70=(a70+a58);
  a58=(a25*a70);
  a58=(a56+a58);
  a58=(a51-a58);
  a71=(a58/a18);
  a71=casadi_fmax(a71,a24);
  a71=casadi_fmin(a71,a22);
  a71=(a17?a71:0);
  a58=casadi_sign(a58);
  a58=(a21?a58:0);
  a71=(a71+a58);
  a58=(a48*a71);
  a12=(a36*a58);
  a38=(a38+a12);
  a12=(a69*a14);
  a72=(a05*a08);
  a12=(a12-a72);
  a72=(a06*a10);
  a12=(a12+a72);
  a62=(a16*a62);
  a12=(a12+a62);
  a62=(a25*a12);
  a62=(a60+a62);
  a62=(a59-a62);
  a72=(a62/a18);
  a72=casadi_fmax(a72,a24);
  a72=casadi_fmin(a72,a22);
  a72=(a17?a72:0);
  a62=casadi_sign(a62);
  a62=(a21?a62:0);
  a72=(a72+a62);
  a62=(a48*a72);
  a73=(a05*a62);
  a38=(a38-a73);
  a57=(a57+a38);
  a38=(a25*a57);
  a38=(a08+a38);
  a73=(a07*a38);
  a04=(a04*a64);
  a74=(a46*a53);
  a75=(a74*a28);
  a04=(a04-a75);
  a04=(a04+a66);
  a75=(a27*a47);
  a76=(a45*a40);
  a75=(a75-a76);
  a04=(a04+a75);
  a04=(a04/a26);
  a75=(a13*a11);
  a76=(a68*a58);
  a75=(a75+a76);
  a76=(a69*a62);
  a75=(a75+a76);
  a04=(a04+a75);
  a75=(a25*a04);
  a75=(a14+a75);
  a76=(a13*a75);
  a73=(a73+a76);
  a74=(a74*a32);
  a61=(a61*a64);
  a74=(a74-a61);
  a74=(a74+a33);
  a27=(a37*a27);
  a27=(a27*a40);
  a37=(a37*a45);
  a37=(a37*a47);
  a27=(a27+a37);
  a41=(a41*a52);
  a27=(a27+a41);
  a74=(a74-a27);
  a74=(a74/a30);
  a11=(a15*a11);
  a58=(a03*a58);
  a11=(a11+a58);
  a62=(a06*a62);
  a11=(a11+a62);
  a74=(a74+a11);
  a11=(a25*a74);
  a11=(a10+a11);
  a62=(a15*a11);
  a73=(a73+a62);
  a63=(a25*a63);
  a63=(a00+a63);
  a63=(a19-a63);
  a62=(a63/a18);
  a62=casadi_fmax(a62,a24);
  a62=casadi_fmin(a62,a22);
  a62=(a17?a62:0);
  a63=casadi_sign(a63);
  a63=(a21?a63:0);
  a62=(a62+a63);
  a63=(a16*a62);
  a73=(a73+a63);
  a63=(2.*a73);
  a09=(a09+a63);
  a63=(a26*a75);
  a58=(a63*a28);
  a27=(a30*a11);
  a41=(a27*a32);
  a58=(a58-a41);
  a58=(a58-a34);
  a41=casadi_sq(a38);
  a52=casadi_sq(a11);
  a37=(a41+a52);
  a37=(a35<a37);
  a47=atan2(a11,a38);
  a45=(a37?a47:0);
  a40=sin(a45);
  a61=casadi_sq(a75);
  a41=(a41+a61);
  a41=(a41+a52);
  a52=(a20*a41);
  a52=(a52*a42);
  a61=(a44*a47);
  a61=(a37?a61:0);
  a61=(a43+a61);
  a61=(a52*a61);
  a76=(a40*a61);
  a45=cos(a45);
  a41=(a41+a35);
  a41=sqrt(a41);
  a41=(a75/a41);
  a41=asin(a41);
  a77=cos(a41);
  a78=(a45*a77);
  a47=casadi_sq(a47);
  a47=(a50*a47);
  a47=(a37?a47:0);
  a37=(a37?a47:0);
  a37=(a49+a37);
  a37=(a37+a39);
  a37=(a52*a37);
  a78=(a78*a37);
  a47=sin(a41);
  a79=(a45*a47);
  a41=(a54*a41);
  a41=(a41+a55);
  a52=(a52*a41);
  a79=(a79*a52);
  a78=(a78+a79);
  a76=(a76-a78);
  a58=(a58+a76);
  a58=(a58/a46);
  a62=(a48*a62);
  a76=(a07*a62);
  a78=(a36*a53);
  a79=(a68*a67);
  a78=(a78+a79);
  a79=(a03*a23);
  a78=(a78+a79);
  a71=(a16*a71);
  a78=(a78+a71);
  a71=(a25*a78);
  a71=(a56+a71);
  a71=(a51-a71);
  a79=(a71/a18);
  a79=casadi_fmax(a79,a24);
  a79=casadi_fmin(a79,a22);
  a79=(a17?a79:0);
  a71=casadi_sign(a71);
  a71=(a21?a71:0);
  a79=(a79+a71);
  a71=(a48*a79);
  a41=(a36*a71);
  a76=(a76+a41);
  a67=(a69*a67);
  a53=(a05*a53);
  a67=(a67-a53);
  a23=(a06*a23);
  a67=(a67+a23);
  a72=(a16*a72);
  a67=(a67+a72);
  a25=(a25*a67);
  a25=(a60+a25);
  a25=(a59-a25);
  a72=(a25/a18);
  a72=casadi_fmax(a72,a24);
  a72=casadi_fmin(a72,a22);
  a72=(a17?a72:0);
  a25=casadi_sign(a25);
  a25=(a21?a25:0);
  a72=(a72+a25);
  a25=(a48*a72);
  a23=(a05*a25);
  a76=(a76-a23);
  a58=(a58+a76);
  a76=(a01*a58);
  a76=(a08+a76);
  a23=(a07*a76);
  a27=(a27*a64);
  a53=(a46*a38);
  a41=(a53*a28);
  a27=(a27-a41);
  a27=(a27+a66);
  a41=(a77*a52);
  a80=(a47*a37);
  a41=(a41-a80);
  a27=(a27+a41);
  a27=(a27/a26);
  a41=(a13*a62);
  a80=(a68*a71);
  a41=(a41+a80);
  a80=(a69*a25);
  a41=(a41+a80);
  a27=(a27+a41);
  a41=(a01*a27);
  a41=(a14+a41);
  a80=(a13*a41);
  a23=(a23+a80);
  a53=(a53*a32);
  a63=(a63*a64);
  a53=(a53-a63);
  a53=(a53+a33);
  a77=(a40*a77);
  a77=(a77*a37);
  a40=(a40*a47);
  a40=(a40*a52);
  a77=(a77+a40);
  a45=(a45*a61);
  a77=(a77+a45);
  a53=(a53-a77);
  a53=(a53/a30);
  a62=(a15*a62);
  a71=(a03*a71);
  a62=(a62+a71);
  a25=(a06*a25);
  a62=(a62+a25);
  a53=(a53+a62);
  a62=(a01*a53);
  a62=(a10+a62);
  a25=(a15*a62);
  a23=(a23+a25);
  a73=(a01*a73);
  a73=(a00+a73);
  a19=(a19-a73);
  a73=(a19/a18);
  a73=casadi_fmax(a73,a24);
  a73=casadi_fmin(a73,a22);
  a73=(a17?a73:0);
  a19=casadi_sign(a19);
  a19=(a21?a19:0);
  a73=(a73+a19);
  a19=(a16*a73);
  a23=(a23+a19);
  a09=(a09+a23);
  a09=(a02*a09);
  a00=(a00+a09);
  if (res[0]!=0) res[0][0]=a00;
  a78=(2.*a78);
  a70=(a70+a78);
  a78=(a36*a38);
  a00=(a68*a75);
  a78=(a78+a00);
  a00=(a03*a11);
  a78=(a78+a00);
  a79=(a16*a79);
  a78=(a78+a79);
  a79=(2.*a78);
  a70=(a70+a79);
  a79=(a36*a76);
  a00=(a68*a41);
  a79=(a79+a00);
  a00=(a03*a62);
  a79=(a79+a00);
  a78=(a01*a78);
  a78=(a56+a78);
  a51=(a51-a78);
  a78=(a51/a18);
  a78=casadi_fmax(a78,a24);
  a78=casadi_fmin(a78,a22);
  a78=(a17?a78:0);
  a51=casadi_sign(a51);
  a51=(a21?a51:0);
  a78=(a78+a51);
  a51=(a16*a78);
  a79=(a79+a51);
  a70=(a70+a79);
  a70=(a02*a70);
  a56=(a56+a70);
  if (res[0]!=0) res[0][1]=a56;
  a67=(2.*a67);
  a12=(a12+a67);
  a75=(a69*a75);
  a38=(a05*a38);
  a75=(a75-a38);
  a11=(a06*a11);
  a75=(a75+a11);
  a72=(a16*a72);
  a75=(a75+a72);
  a72=(2.*a75);
  a12=(a12+a72);
  a72=(a69*a41);
  a11=(a05*a76);
  a72=(a72-a11);
  a11=(a06*a62);
  a72=(a72+a11);
  a01=(a01*a75);
  a01=(a60+a01);
  a59=(a59-a01);
  a18=(a59/a18);
  a18=casadi_fmax(a18,a24);
  a18=casadi_fmin(a18,a22);
  a17=(a17?a18:0);
  a59=casadi_sign(a59);
  a21=(a21?a59:0);
  a17=(a17+a21);
  a16=(a16*a17);
  a72=(a72+a16);
  a12=(a12+a72);
  a12=(a02*a12);
  a60=(a60+a12);
  if (res[0]!=0) res[0][2]=a60;
  a57=(2.*a57);
  a29=(a29+a57);
  a58=(2.*a58);
  a29=(a29+a58);
  a58=(a26*a41);
  a57=(a58*a28);
  a60=(a30*a62);
  a12=(a60*a32);
  a57=(a57-a12);
  a57=(a57-a34);
  a34=casadi_sq(a76);
  a12=casadi_sq(a62);
  a72=(a34+a12);
  a72=(a35<a72);
  a62=atan2(a62,a76);
  a16=(a72?a62:0);
  a21=sin(a16);
  a59=casadi_sq(a41);
  a34=(a34+a59);
  a34=(a34+a12);
  a20=(a20*a34);
  a20=(a20*a42);
  a44=(a44*a62);
  a44=(a72?a44:0);
  a43=(a43+a44);
  a43=(a20*a43);
  a44=(a21*a43);
  a16=cos(a16);
  a34=(a34+a35);
  a34=sqrt(a34);
  a41=(a41/a34);
  a41=asin(a41);
  a34=cos(a41);
  a35=(a16*a34);
  a62=casadi_sq(a62);
  a50=(a50*a62);
  a50=(a72?a50:0);
  a72=(a72?a50:0);
  a49=(a49+a72);
  a49=(a49+a39);
  a49=(a20*a49);
  a35=(a35*a49);
  a39=sin(a41);
  a72=(a16*a39);
  a54=(a54*a41);
  a54=(a54+a55);
  a20=(a20*a54);
  a72=(a72*a20);
  a35=(a35+a72);
  a44=(a44-a35);
  a57=(a57+a44);
  a57=(a57/a46);
  a73=(a48*a73);
  a07=(a07*a73);
  a78=(a48*a78);
  a36=(a36*a78);
  a07=(a07+a36);
  a48=(a48*a17);
  a05=(a05*a48);
  a07=(a07-a05);
  a57=(a57+a07);
  a29=(a29+a57);
  a29=(a02*a29);
  a08=(a08+a29);
  if (res[0]!=0) res[0][3]=a08;
  a04=(2.*a04);
  a31=(a31+a04);
  a27=(2.*a27);
  a31=(a31+a27);
  a60=(a60*a64);
  a46=(a46*a76);
  a28=(a46*a28);
  a60=(a60-a28);
  a60=(a60+a66);
  a66=(a34*a20);
  a28=(a39*a49);
  a66=(a66-a28);
  a60=(a60+a66);
  a60=(a60/a26);
  a13=(a13*a73);
  a68=(a68*a78);
  a13=(a13+a68);
  a69=(a69*a48);
  a13=(a13+a69);
  a60=(a60+a13);
  a31=(a31+a60);
  a31=(a02*a31);
  a14=(a14+a31);
  if (res[0]!=0) res[0][4]=a14;
  a74=(2.*a74);
  a65=(a65+a74);
  a53=(2.*a53);
  a65=(a65+a53);
  a46=(a46*a32);
  a58=(a58*a64);
  a46=(a46-a58);
  a46=(a46+a33);
  a34=(a21*a34);
  a34=(a34*a49);
  a21=(a21*a39);
  a21=(a21*a20);
  a34=(a34+a21);
  a16=(a16*a43);
  a34=(a34+a16);
  a46=(a46-a34);
  a46=(a46/a30);
  a15=(a15*a73);
  a03=(a03*a78);
  a15=(a15+a03);
  a06=(a06*a48);
  a15=(a15+a06);
  a46=(a46+a15);
  a65=(a65+a46);
  a02=(a02*a65);
  a10=(a10+a02);
  if (res[0]!=0) res[0][5]=a10;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_step(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int glider_observer_step_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void glider_observer_step_release(int mem) {
}

CASADI_SYMBOL_EXPORT void glider_observer_step_incref(void) {
}

CASADI_SYMBOL_EXPORT void glider_observer_step_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_step_n_in(void) { return 6;}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_step_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real glider_observer_step_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_step_name_in(casadi_int i) {
  switch (i) {
    case 0: return "z_hat";
    case 1: return "y";
    case 2: return "u";
    case 3: return "p";
    case 4: return "obs_gains";
    case 5: return "h";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_step_name_out(casadi_int i) {
  switch (i) {
    case 0: return "z_hat_next";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_step_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    case 4: return casadi_s2;
    case 5: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_step_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int glider_observer_step_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_step_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* glider_observer_design:(x[12],u[3],p[33])->(M[3x3]) */
static int casadi_f2(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57;
  a00=arg[0]? arg[0][5] : 0;
  a01=cos(a00);
  a02=arg[0]? arg[0][4] : 0;
  a03=cos(a02);
  a04=(a01*a03);
  a05=9.9999999999999992e-25;
  a06=arg[0]? arg[0][6] : 0;
  a07=casadi_sq(a06);
  a08=arg[0]? arg[0][8] : 0;
  a09=casadi_sq(a08);
  a10=(a07+a09);
  a10=(a05<a10);
  a11=5.0000000000000000e-01;
  a12=arg[2]? arg[2][0] : 0;
  a11=(a11*a12);
  a12=arg[0]? arg[0][7] : 0;
  a13=casadi_sq(a12);
  a13=(a07+a13);
  a13=(a13+a09);
  a14=(a11*a13);
  a15=arg[2]? arg[2][2] : 0;
  a14=(a14*a15);
  a16=arg[2]? arg[2][15] : 0;
  a17=arg[2]? arg[2][16] : 0;
  a18=atan2(a08,a06);
  a19=(a17*a18);
  a19=(a10?a19:0);
  a16=(a16+a19);
  a19=(a14*a16);
  a20=(a10?a18:0);
  a21=cos(a20);
  a09=(a09+a07);
  a07=(a08/a09);
  a22=(a21*a07);
  a23=(a19*a22);
  a23=(-a23);
  a23=(a10?a23:0);
  a20=sin(a20);
  a24=(2.*a06);
  a24=(a11*a24);
  a24=(a15*a24);
  a25=(a16*a24);
  a26=(a17*a07);
  a26=(a14*a26);
  a26=(-a26);
  a26=(a10?a26:0);
  a25=(a25+a26);
  a26=(a20*a25);
  a23=(a23+a26);
  a26=arg[2]? arg[2][12] : 0;
  a27=arg[2]? arg[2][13] : 0;
  a28=casadi_sq(a18);
  a28=(a27*a28);
  a28=(a10?a28:0);
  a28=(a10?a28:0);
  a26=(a26+a28);
  a28=arg[2]? arg[2][14] : 0;
  a29=arg[1]? arg[1][2] : 0;
  a30=casadi_sq(a29);
  a28=(a28*a30);
  a26=(a26+a28);
  a28=(a14*a26);
  a13=(a13+a05);
  a13=sqrt(a13);
  a05=(a12/a13);
  a30=asin(a05);
  a31=cos(a30);
  a32=(a20*a07);
  a33=(a31*a32);
  a33=(a10?a33:0);
  a34=sin(a30);
  a35=(a05/a13);
  a36=(a06/a13);
  a36=(a35*a36);
  a37=1.;
  a38=casadi_sq(a05);
  a37=(a37-a38);
  a37=sqrt(a37);
  a36=(a36/a37);
  a38=(a34*a36);
  a39=(a21*a38);
  a33=(a33+a39);
  a33=(a28*a33);
  a39=(a21*a31);
  a40=(a26*a24);
  a18=(2.*a18);
  a07=(a18*a07);
  a07=(a27*a07);
  a07=(a14*a07);
  a07=(-a07);
  a07=(a10?a07:0);
  a07=(a10?a07:0);
  a40=(a40+a07);
  a07=(a39*a40);
  a33=(a33+a07);
  a07=arg[2]? arg[2][17] : 0;
  a30=(a07*a30);
  a41=arg[2]? arg[2][18] : 0;
  a41=(a41*a29);
  a30=(a30+a41);
  a41=(a14*a30);
  a29=(a34*a32);
  a29=(a10?a29:0);
  a42=(a31*a36);
  a43=(a21*a42);
  a29=(a29-a43);
  a29=(a41*a29);
  a43=(a21*a34);
  a24=(a30*a24);
  a36=(a07*a36);
  a36=(a14*a36);
  a24=(a24-a36);
  a36=(a43*a24);
  a29=(a29+a36);
  a33=(a33+a29);
  a23=(a23-a33);
  a33=arg[2]? arg[2][3] : 0;
  a23=(a23/a33);
  a29=(a04*a23);
  a02=sin(a02);
  a36=(a01*a02);
  a44=arg[0]? arg[0][3] : 0;
  a45=sin(a44);
  a46=(a36*a45);
  a00=sin(a00);
  a44=cos(a44);
  a47=(a00*a44);
  a46=(a46-a47);
  a47=(a41*a38);
  a48=(a31*a24);
  a47=(a47+a48);
  a48=(a34*a40);
  a49=(a28*a42);
  a48=(a48-a49);
  a47=(a47-a48);
  a48=arg[0]? arg[0][11] : 0;
  a49=(a48*a33);
  a47=(a47-a49);
  a49=arg[2]? arg[2][4] : 0;
  a47=(a47/a49);
  a50=(a46*a47);
  a29=(a29+a50);
  a50=(a00*a45);
  a51=(a36*a44);
  a50=(a50+a51);
  a51=arg[0]? arg[0][10] : 0;
  a52=(a51*a33);
  a53=(a31*a22);
  a53=(-a53);
  a53=(a10?a53:0);
  a38=(a20*a38);
  a53=(a53+a38);
  a53=(a28*a53);
  a38=(a20*a31);
  a40=(a38*a40);
  a53=(a53+a40);
  a22=(a34*a22);
  a22=(-a22);
  a22=(a10?a22:0);
  a42=(a20*a42);
  a22=(a22-a42);
  a22=(a41*a22);
  a42=(a20*a34);
  a24=(a42*a24);
  a22=(a22+a24);
  a53=(a53+a22);
  a32=(a19*a32);
  a32=(a10?a32:0);
  a25=(a21*a25);
  a32=(a32+a25);
  a53=(a53+a32);
  a52=(a52-a53);
  a53=arg[2]? arg[2][5] : 0;
  a52=(a52/a53);
  a32=(a50*a52);
  a29=(a29+a32);
  a32=(a29*a04);
  a25=(a48*a49);
  a12=(2.*a12);
  a12=(a11*a12);
  a12=(a15*a12);
  a22=(a16*a12);
  a24=(a20*a22);
  a40=(a26*a12);
  a54=(a39*a40);
  a55=(1./a13);
  a05=(a35*a05);
  a55=(a55-a05);
  a55=(a55/a37);
  a05=(a34*a55);
  a56=(a21*a05);
  a56=(a28*a56);
  a54=(a54-a56);
  a56=(a31*a55);
  a57=(a21*a56);
  a57=(a41*a57);
  a12=(a30*a12);
  a55=(a07*a55);
  a55=(a14*a55);
  a12=(a12+a55);
  a55=(a43*a12);
  a57=(a57+a55);
  a54=(a54+a57);
  a24=(a24-a54);
  a25=(a25+a24);
  a25=(a25/a33);
  a24=(a04*a25);
  a54=(a31*a12);
  a57=(a41*a05);
  a54=(a54-a57);
  a57=(a28*a56);
  a55=(a34*a40);
  a57=(a57+a55);
  a54=(a54-a57);
  a54=(a54/a49);
  a57=(a46*a54);
  a24=(a24+a57);
  a57=arg[0]? arg[0][9] : 0;
  a55=(a57*a49);
  a40=(a38*a40);
  a05=(a20*a05);
  a05=(a28*a05);
  a40=(a40-a05);
  a56=(a20*a56);
  a56=(a41*a56);
  a12=(a42*a12);
  a56=(a56+a12);
  a40=(a40+a56);
  a22=(a21*a22);
  a40=(a40+a22);
  a55=(a55+a40);
  a55=(a55/a53);
  a40=(a50*a55);
  a24=(a24-a40);
  a40=(a24*a46);
  a32=(a32+a40);
  a06=(a06/a09);
  a09=(a21*a06);
  a40=(a19*a09);
  a40=(a10?a40:0);
  a22=(2.*a08);
  a11=(a11*a22);
  a15=(a15*a11);
  a16=(a16*a15);
  a17=(a17*a06);
  a17=(a14*a17);
  a17=(a10?a17:0);
  a16=(a16+a17);
  a17=(a20*a16);
  a40=(a40+a17);
  a17=(a20*a06);
  a11=(a31*a17);
  a11=(-a11);
  a11=(a10?a11:0);
  a08=(a08/a13);
  a35=(a35*a08);
  a35=(a35/a37);
  a37=(a34*a35);
  a08=(a21*a37);
  a11=(a11+a08);
  a11=(a28*a11);
  a26=(a26*a15);
  a18=(a18*a06);
  a27=(a27*a18);
  a27=(a14*a27);
  a27=(a10?a27:0);
  a27=(a10?a27:0);
  a26=(a26+a27);
  a39=(a39*a26);
  a11=(a11+a39);
  a39=(a34*a17);
  a39=(-a39);
  a39=(a10?a39:0);
  a27=(a31*a35);
  a18=(a21*a27);
  a39=(a39-a18);
  a39=(a41*a39);
  a30=(a30*a15);
  a07=(a07*a35);
  a14=(a14*a07);
  a30=(a30-a14);
  a43=(a43*a30);
  a39=(a39+a43);
  a11=(a11+a39);
  a40=(a40-a11);
  a11=(a51*a53);
  a40=(a40-a11);
  a40=(a40/a33);
  a33=(a04*a40);
  a11=(a57*a53);
  a39=(a41*a37);
  a43=(a31*a30);
  a39=(a39+a43);
  a43=(a34*a26);
  a14=(a28*a27);
  a43=(a43-a14);
  a39=(a39-a43);
  a11=(a11+a39);
  a11=(a11/a49);
  a49=(a46*a11);
  a33=(a33+a49);
  a31=(a31*a09);
  a31=(a10?a31:0);
  a37=(a20*a37);
  a31=(a31+a37);
  a28=(a28*a31);
  a38=(a38*a26);
  a28=(a28+a38);
  a34=(a34*a09);
  a34=(a10?a34:0);
  a20=(a20*a27);
  a34=(a34-a20);
  a41=(a41*a34);
  a42=(a42*a30);
  a41=(a41+a42);
  a28=(a28+a41);
  a19=(a19*a17);
  a19=(-a19);
  a10=(a10?a19:0);
  a21=(a21*a16);
  a10=(a10+a21);
  a28=(a28+a10);
  a28=(a28/a53);
  a53=(a50*a28);
  a33=(a33-a53);
  a53=(a33*a50);
  a32=(a32+a53);
  a53=(a44*a51);
  a10=(a45*a48);
  a53=(a53-a10);
  a10=(a03*a53);
  a21=(a01*a10);
  a16=casadi_fabs(a03);
  a19=1.0000000000000001e-09;
  a16=(a16<a19);
  a17=0.;
  a17=(a03<a17);
  a41=-1.0000000000000001e-09;
  a41=(a17?a41:0);
  a17=(!a17);
  a17=(a17?a19:0);
  a41=(a41+a17);
  a41=(a16?a41:0);
  a16=(!a16);
  a16=(a16?a03:0);
  a41=(a41+a16);
  a16=(a45/a41);
  a16=(a16*a51);
  a17=(a44/a41);
  a17=(a17*a48);
  a16=(a16+a17);
  a17=(a00*a16);
  a19=(a02*a17);
  a21=(a21-a19);
  a19=(a45*a21);
  a41=(a02/a41);
  a42=(a41*a45);
  a42=(a42*a51);
  a57=(a57+a42);
  a41=(a44*a41);
  a41=(a41*a48);
  a57=(a57+a41);
  a41=(a44*a57);
  a48=(a36*a41);
  a19=(a19+a48);
  a16=(a01*a16);
  a48=(a44*a16);
  a57=(a45*a57);
  a42=(a00*a57);
  a48=(a48-a42);
  a19=(a19-a48);
  a48=(a19*a46);
  a42=(a03*a17);
  a53=(a02*a53);
  a51=(a01*a53);
  a42=(a42+a51);
  a51=(a42*a04);
  a48=(a48-a51);
  a51=(a45*a16);
  a30=(a00*a41);
  a51=(a51+a30);
  a21=(a44*a21);
  a36=(a36*a57);
  a21=(a21-a36);
  a51=(a51+a21);
  a21=(a51*a50);
  a48=(a48+a21);
  a32=(a32+a48);
  if (res[0]!=0) res[0][0]=a32;
  a32=(a00*a03);
  a48=(a32*a23);
  a21=(a01*a44);
  a36=(a00*a02);
  a30=(a36*a45);
  a21=(a21+a30);
  a30=(a21*a47);
  a48=(a48+a30);
  a30=(a36*a44);
  a34=(a01*a45);
  a30=(a30-a34);
  a34=(a30*a52);
  a48=(a48+a34);
  a34=(a48*a04);
  a20=(a32*a25);
  a27=(a21*a54);
  a20=(a20+a27);
  a27=(a30*a55);
  a20=(a20-a27);
  a27=(a20*a46);
  a34=(a34+a27);
  a27=(a32*a40);
  a09=(a21*a11);
  a27=(a27+a09);
  a09=(a30*a28);
  a27=(a27-a09);
  a09=(a27*a50);
  a34=(a34+a09);
  a09=(a03*a16);
  a38=(a00*a53);
  a09=(a09-a38);
  a38=(a09*a04);
  a16=(a02*a16);
  a00=(a00*a10);
  a16=(a16+a00);
  a00=(a45*a16);
  a26=(a36*a41);
  a00=(a00+a26);
  a26=(a44*a17);
  a31=(a01*a57);
  a26=(a26+a31);
  a00=(a00-a26);
  a26=(a00*a46);
  a38=(a38+a26);
  a16=(a44*a16);
  a36=(a36*a57);
  a16=(a16-a36);
  a01=(a01*a41);
  a17=(a45*a17);
  a01=(a01-a17);
  a16=(a16-a01);
  a01=(a16*a50);
  a38=(a38+a01);
  a34=(a34+a38);
  if (res[0]!=0) res[0][1]=a34;
  a34=(a03*a45);
  a47=(a34*a47);
  a23=(a02*a23);
  a47=(a47-a23);
  a23=(a03*a44);
  a52=(a23*a52);
  a47=(a47+a52);
  a52=(a47*a04);
  a54=(a34*a54);
  a25=(a02*a25);
  a54=(a54-a25);
  a55=(a23*a55);
  a54=(a54-a55);
  a55=(a54*a46);
  a52=(a52+a55);
  a11=(a34*a11);
  a40=(a02*a40);
  a11=(a11-a40);
  a28=(a23*a28);
  a11=(a11-a28);
  a28=(a11*a50);
  a52=(a52+a28);
  a41=(a03*a41);
  a45=(a45*a53);
  a41=(a41-a45);
  a46=(a41*a46);
  a04=(a10*a04);
  a46=(a46-a04);
  a44=(a44*a53);
  a03=(a03*a57);
  a44=(a44+a03);
  a50=(a44*a50);
  a46=(a46-a50);
  a52=(a52+a46);
  if (res[0]!=0) res[0][2]=a52;
  a52=(a29*a32);
  a46=(a24*a21);
  a52=(a52+a46);
  a46=(a33*a30);
  a52=(a52+a46);
  a46=(a19*a21);
  a50=(a42*a32);
  a46=(a46-a50);
  a50=(a51*a30);
  a46=(a46+a50);
  a52=(a52+a46);
  if (res[0]!=0) res[0][3]=a52;
  a52=(a48*a32);
  a46=(a20*a21);
  a52=(a52+a46);
  a46=(a27*a30);
  a52=(a52+a46);
  a46=(a09*a32);
  a50=(a00*a21);
  a46=(a46+a50);
  a50=(a16*a30);
  a46=(a46+a50);
  a52=(a52+a46);
  if (res[0]!=0) res[0][4]=a52;
  a52=(a47*a32);
  a46=(a54*a21);
  a52=(a52+a46);
  a46=(a11*a30);
  a52=(a52+a46);
  a21=(a41*a21);
  a32=(a10*a32);
  a21=(a21-a32);
  a30=(a44*a30);
  a21=(a21-a30);
  a52=(a52+a21);
  if (res[0]!=0) res[0][5]=a52;
  a24=(a24*a34);
  a29=(a29*a02);
  a24=(a24-a29);
  a33=(a33*a23);
  a24=(a24+a33);
  a42=(a42*a02);
  a19=(a19*a34);
  a42=(a42+a19);
  a51=(a51*a23);
  a42=(a42+a51);
  a24=(a24+a42);
  if (res[0]!=0) res[0][6]=a24;
  a20=(a20*a34);
  a48=(a48*a02);
  a20=(a20-a48);
  a27=(a27*a23);
  a20=(a20+a27);
  a00=(a00*a34);
  a09=(a09*a02);
  a00=(a00-a09);
  a16=(a16*a23);
  a00=(a00+a16);
  a20=(a20+a00);
  if (res[0]!=0) res[0][7]=a20;
  a54=(a54*a34);
  a47=(a47*a02);
  a54=(a54-a47);
  a11=(a11*a23);
  a54=(a54+a11);
  a10=(a10*a02);
  a41=(a41*a34);
  a10=(a10+a41);
  a44=(a44*a23);
  a10=(a10-a44);
  a54=(a54+a10);
  if (res[0]!=0) res[0][8]=a54;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_design(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f2(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int glider_observer_design_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void glider_observer_design_release(int mem) {
}

CASADI_SYMBOL_EXPORT void glider_observer_design_incref(void) {
}

CASADI_SYMBOL_EXPORT void glider_observer_design_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_design_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int glider_observer_design_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real glider_observer_design_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_design_name_in(casadi_int i) {
  switch (i) {
    case 0: return "x";
    case 1: return "u";
    case 2: return "p";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* glider_observer_design_name_out(casadi_int i) {
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_design_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s5;
    case 1: return casadi_s2;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* glider_observer_design_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s6;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int glider_observer_design_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int glider_observer_design_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


