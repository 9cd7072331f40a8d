/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_weld', grasps FF.
 * inputs hash 571064b7fedd7ecf; `make generate` rebuilds it from derive/ and the system file. */
/* Lane (SIMD) versions of the kernels, printed by derive/simd.py from the same CasADi functions as
 * the scalar file; compiled with the host's vector instructions (coopdyn.build.SIMD_FLAGS). */
#define CD_VECTOR
#include <math.h>
/* ---------------------------------------------------------------------------------------------
 * coopdyn math helpers (template derive/templates/cd_math.h), used instead of libm's sin, cos,
 * fmax and fmin by every generated kernel, scalar (cd_sin, ...) and across SIMD lanes (cd_vsin,
 * ... in the batch files). Both versions do the same IEEE operations in the same order, so a lane
 * of a batch equals the scalar run bit for bit (no fast-math, no FMA contraction: the runtime
 * compiles with -ffp-contract=off). libm's own sin could not be vectorised that way.
 * sin/cos: x = n pi/2 + r with n = nearest integer (Cody-Waite, pi/2 in three parts, the first
 * two exact in 33 bits so n * part is exact for |n| < 2^20, plus a fourth tail term), then Cephes'
 * minimax polynomials on |r| <= pi/4 (within 2 ulp of libm, tested); sin x = x for |x| < 2^-27. |x| > CD_TRIG_MAX, inf and NaN go to libm.
 * ------------------------------------------------------------------------------------------- */
#ifndef CD_MATH_H
#define CD_MATH_H
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "coopdyn's kernels need double arithmetic evaluated in double (SSE2), not in x87 extended precision"
#endif

#define CD_TRIG_MAX 1.0e5
#define CD_2_PI 6.36619772367581382433e-01
#define CD_MAGIC 6755399441055744.0 /* 1.5 * 2^52: x + CD_MAGIC - CD_MAGIC rounds x to an integer */
#define CD_PIO2_1 1.57079632673412561417e+00
#define CD_PIO2_2 6.07710050630396597660e-11
#define CD_PIO2_3 2.02226624871116645580e-21
#define CD_PIO2_3T 8.47842766036889956997e-32
#define CD_TINY 7.450580596923828125e-9 /* 2^-27: sin x rounds to x below it (keeps -0) */
#define CD_S0 1.58962301576546568060e-10
#define CD_S1 -2.50507477628578072866e-8
#define CD_S2 2.75573136213857245213e-6
#define CD_S3 -1.98412698295895385996e-4
#define CD_S4 8.33333333332211858878e-3
#define CD_S5 -1.66666666666666307295e-1
#define CD_C0 -1.13585365213876817300e-11
#define CD_C1 2.08757008419747316778e-9
#define CD_C2 -2.75573141792967388112e-7
#define CD_C3 2.48015872888517045348e-5
#define CD_C4 -1.38888888888730564116e-3
#define CD_C5 4.16666666666665929218e-2

/* r = x - n pi/2, its square z, the quadrant n mod 4; then sin r and cos r */
static inline void cd_reduce(double x, double* r, double* z, long long* q)
{
  double nb = x * CD_2_PI + CD_MAGIC, n = nb - CD_MAGIC, rr;
  uint64_t bits;
  memcpy(&bits, &nb, sizeof bits);
  *q = (long long)(bits & 3u);
  rr = x - n * CD_PIO2_1;
  rr = rr - n * CD_PIO2_2;
  rr = rr - n * CD_PIO2_3;
  rr = rr - n * CD_PIO2_3T;
  *r = rr;
  *z = rr * rr;
}

static inline double cd_sin_r(double r, double z)
{
  return r + r * z * (((((CD_S0 * z + CD_S1) * z + CD_S2) * z + CD_S3) * z + CD_S4) * z + CD_S5);
}

static inline double cd_cos_r(double z)
{
  return 1.0 - 0.5 * z + z * z * (((((CD_C0 * z + CD_C1) * z + CD_C2) * z + CD_C3) * z + CD_C4) * z + CD_C5);
}

static inline double cd_sin(double x)
{
  double r, z, v;
  long long q;
  if (!(fabs(x) <= CD_TRIG_MAX)) return sin(x);
  cd_reduce(x, &r, &z, &q);
  v = (q & 1) ? cd_cos_r(z) : cd_sin_r(r, z);
  v = (q & 2) ? -v : v;
  return fabs(x) < CD_TINY ? x : v;
}

static inline double cd_cos(double x)
{
  double r, z, v;
  long long q;
  if (!(fabs(x) <= CD_TRIG_MAX)) return cos(x);
  cd_reduce(x, &r, &z, &q);
  v = (q & 1) ? cd_sin_r(r, z) : cd_cos_r(z);
  return ((q + 1) & 2) ? -v : v;
}

/* x86's maxsd semantics with C99's NaN rule: the larger; the other one if either is NaN. */
static inline double cd_fmax(double x, double y) { return (x > y || y != y) ? x : y; }
static inline double cd_fmin(double x, double y) { return (x < y || y != y) ? x : y; }

#ifdef CD_VECTOR
/* ---- the same across CD_LANES members: GCC/Clang vector extensions, lane l = member l ---- */
#ifndef CD_LANES
#if defined(__AVX512F__)
#define CD_LANES 8
#else
#define CD_LANES 4
#endif
#endif
typedef double cdv __attribute__((vector_size(8 * CD_LANES)));
typedef long long cdl __attribute__((vector_size(8 * CD_LANES)));

static inline cdv cd_splat(double x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = x;
  return v;
}
static inline cdl cd_lsplat(long long x)
{
  cdl v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = x;
  return v;
}
/* m: lane masks (-1 true, 0 false) from a vector comparison */
static inline cdv cd_sel(cdl m, cdv a, cdv b) { return (cdv)((m & (cdl)a) | (~m & (cdl)b)); }
static inline cdv cd_b2d(cdl m) { return (cdv)(m & (cdl)cd_splat(1.0)); }            /* 1.0 / 0.0 */
static inline cdv cd_vif0(cdv c, cdv x) { return (cdv)((c != cd_splat(0.0)) & (cdl)x); } /* c ? x : 0 */
static inline cdv cd_vfabs(cdv x) { return (cdv)((cdl)x & cd_lsplat(0x7fffffffffffffffLL)); }
static inline cdv cd_vfmax(cdv x, cdv y) { return cd_sel((x > y) | (y != y), x, y); }
static inline cdv cd_vfmin(cdv x, cdv y) { return cd_sel((x < y) | (y != y), x, y); }
static inline cdv cd_vsqrt(cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = sqrt(x[l]);  /* vectorised: -fno-math-errno */
  return v;
}
static inline cdv cd_vfloor(cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = floor(x[l]);
  return v;
}
static inline cdv cd_vatan2(cdv y, cdv x)
{
  cdv v;
  int l;
  for (l = 0; l < CD_LANES; ++l) v[l] = atan2(y[l], x[l]);
  return v;
}

static inline cdv cd_vsin_r(cdv r, cdv z)
{
  return r + r * z * (((((cd_splat(CD_S0) * z + cd_splat(CD_S1)) * z + cd_splat(CD_S2)) * z + cd_splat(CD_S3)) * z
                       + cd_splat(CD_S4)) * z + cd_splat(CD_S5));
}
static inline cdv cd_vcos_r(cdv z)
{
  return cd_splat(1.0) - cd_splat(0.5) * z + z * z * (((((cd_splat(CD_C0) * z + cd_splat(CD_C1)) * z
         + cd_splat(CD_C2)) * z + cd_splat(CD_C3)) * z + cd_splat(CD_C4)) * z + cd_splat(CD_C5));
}

/* which = 0 sin, 1 cos */
static inline cdv cd_vtrig(cdv x, int which)
{
  cdv nb = x * cd_splat(CD_2_PI) + cd_splat(CD_MAGIC), n = nb - cd_splat(CD_MAGIC), r, z, s, c, v;
  cdl q = (cdl)nb & cd_lsplat(3), big = ~(cd_vfabs(x) <= cd_splat(CD_TRIG_MAX));
  int l, any = 0;
  r = x - n * cd_splat(CD_PIO2_1);
  r = r - n * cd_splat(CD_PIO2_2);
  r = r - n * cd_splat(CD_PIO2_3);
  r = r - n * cd_splat(CD_PIO2_3T);
  z = r * r;
  s = cd_vsin_r(r, z);
  c = cd_vcos_r(z);
  if (which == 0) {
    v = cd_sel((q & cd_lsplat(1)) != cd_lsplat(0), c, s);
    v = cd_sel((q & cd_lsplat(2)) != cd_lsplat(0), -v, v);
    v = cd_sel(cd_vfabs(x) < cd_splat(CD_TINY), x, v);
  } else {
    v = cd_sel((q & cd_lsplat(1)) != cd_lsplat(0), s, c);
    v = cd_sel(((q + cd_lsplat(1)) & cd_lsplat(2)) != cd_lsplat(0), -v, v);
  }
  for (l = 0; l < CD_LANES; ++l) any |= big[l] != 0;
  if (any)
    for (l = 0; l < CD_LANES; ++l)
      if (big[l]) v[l] = which == 0 ? sin(x[l]) : cos(x[l]);
  return v;
}
static inline cdv cd_vsin(cdv x) { return cd_vtrig(x, 0); }
static inline cdv cd_vcos(cdv x) { return cd_vtrig(x, 1); }
#endif /* CD_VECTOR */
#endif /* CD_MATH_H */
#define casadi_real double
#define casadi_int long long int
#ifndef CASADI_SYMBOL_EXPORT
#if defined(__GNUC__)
#define CASADI_SYMBOL_EXPORT __attribute__((visibility("default")))
#else
#define CASADI_SYMBOL_EXPORT
#endif
#endif

static void two_arm_weld_FF_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2;
  a0 = arg[0][3];
  res[0][0] = a0;
  a0 = arg[0][4];
  res[0][1] = a0;
  a1 = arg[0][5];
  res[0][2] = a1;
  a1 = arg[0][6];
  res[0][3] = a1;
  a1 = arg[0][7];
  res[0][4] = a1;
  a2 = arg[0][8];
  res[0][5] = a2;
  a2 = arg[0][0];
  res[0][6] = a2;
  a2 = arg[0][1];
  res[0][7] = a2;
  a2 = arg[0][2];
  res[0][8] = a2;
  a2 = arg[0][12];
  res[1][0] = a2;
  a2 = arg[0][13];
  res[1][1] = a2;
  a2 = arg[0][14];
  res[1][2] = a2;
  a2 = arg[0][15];
  res[1][3] = a2;
  a2 = arg[0][16];
  res[1][4] = a2;
  a2 = arg[0][17];
  res[1][5] = a2;
  a2 = arg[0][9];
  res[1][6] = a2;
  a2 = arg[0][10];
  res[1][7] = a2;
  a2 = arg[0][11];
  res[1][8] = a2;
  a0 = cd_vsin(a0);
  res[2][0] = a0;
  a1 = cd_vsin(a1);
  res[2][1] = a1;
}
static void two_arm_weld_FF_cstep_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105, a106, a107, a108, a109, a110, a111;
  cdv a112, a113, a114, a115, a116, a117, a118, a119, a120, a121, a122, a123, a124, a125, a126, a127;
  cdv a128, a129, a130, a131, a132, a133, a134, a135, a136, a137, a138, a139, a140, a141, a142, a143;
  cdv a144, a145, a146, a147, a148, a149, a150, a151, a152, a153, a154, a155, a156, a157, a158, a159;
  cdv a160, a161, a162, a163, a164, a165, a166, a167, a168, a169, a170, a171, a172, a173, a174, a175;
  cdv a176, a177, a178, a179, a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  cdv a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203, a204, a205, a206, a207;
  cdv a208, a209, a210, a211, a212, a213, a214;
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][9];
  a4 = cd_splat(2.0);
  a4 = a1 / a4;
  a5 = arg[2][0];
  a6 = cd_splat(0.0);
  a7 = arg[4][0];
  a8 = arg[0][2];
  a9 = cd_vcos(a8);
  a10 = arg[4][4];
  a11 = a9 * a10;
  a12 = cd_vsin(a8);
  a13 = arg[4][5];
  a14 = a12 * a13;
  a11 = a11 - a14;
  a14 = a0 + a11;
  a15 = arg[4][2];
  a14 = a14 - a15;
  a14 = a7 * a14;
  a16 = arg[4][1];
  a17 = arg[0][1];
  a18 = a12 * a10;
  a19 = a9 * a13;
  a18 = a18 + a19;
  a19 = a17 + a18;
  a20 = arg[4][3];
  a19 = a19 - a20;
  a19 = a16 * a19;
  a14 = a14 + a19;
  a19 = -a14;
  a19 = cd_b2d(a6 < a19);
  a21 = arg[4][6];
  a14 = a21 * a14;
  a22 = arg[4][7];
  a23 = arg[0][11];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][10];
  a26 = a23 * a11;
  a26 = a25 + a26;
  a26 = a16 * a26;
  a24 = a24 + a26;
  a24 = a22 * a24;
  a14 = a14 + a24;
  a14 = -a14;
  a14 = cd_vfmax(a6, a14);
  a24 = a14 * a7;
  a26 = cd_vif0(a19, a24);
  a26 = a5 + a26;
  a27 = arg[3][62];
  a28 = arg[3][64];
  a29 = a27 * a28;
  a26 = a26 + a29;
  a30 = arg[3][19];
  a31 = arg[3][0];
  a32 = arg[3][2];
  a33 = arg[0][3];
  a34 = cd_vcos(a33);
  a35 = a32 * a34;
  a35 = a31 + a35;
  a36 = arg[3][3];
  a37 = arg[0][4];
  a38 = a33 + a37;
  a39 = cd_vcos(a38);
  a40 = a36 * a39;
  a40 = a35 + a40;
  a41 = arg[3][4];
  a42 = arg[0][5];
  a43 = a38 + a42;
  a44 = cd_vcos(a43);
  a45 = a41 * a44;
  a46 = a40 + a45;
  a47 = arg[3][17];
  a48 = a9 * a47;
  a49 = arg[3][18];
  a50 = a12 * a49;
  a48 = a48 - a50;
  a50 = a0 + a48;
  a50 = a46 - a50;
  a50 = a30 * a50;
  a51 = arg[3][20];
  a52 = arg[3][1];
  a53 = cd_vsin(a33);
  a54 = a32 * a53;
  a54 = a52 + a54;
  a38 = cd_vsin(a38);
  a55 = a36 * a38;
  a55 = a54 + a55;
  a56 = cd_vsin(a43);
  a57 = a41 * a56;
  a58 = a55 + a57;
  a59 = a58 - a52;
  a60 = arg[0][12];
  a61 = a59 * a60;
  a62 = a58 - a54;
  a63 = arg[0][13];
  a64 = a62 * a63;
  a61 = a61 + a64;
  a64 = arg[0][14];
  a65 = a57 * a64;
  a61 = a61 + a65;
  a65 = a12 * a47;
  a66 = a9 * a49;
  a65 = a65 + a66;
  a66 = a23 * a65;
  a66 = a3 - a66;
  a61 = a61 + a66;
  a61 = a51 * a61;
  a50 = a50 - a61;
  a26 = a26 + a50;
  a61 = arg[3][50];
  a66 = arg[3][31];
  a67 = arg[3][33];
  a68 = arg[0][6];
  a69 = cd_vcos(a68);
  a70 = a67 * a69;
  a70 = a66 + a70;
  a71 = arg[3][34];
  a72 = arg[0][7];
  a73 = a68 + a72;
  a74 = cd_vcos(a73);
  a75 = a71 * a74;
  a75 = a70 + a75;
  a76 = arg[3][35];
  a77 = arg[0][8];
  a78 = a73 + a77;
  a79 = cd_vcos(a78);
  a80 = a76 * a79;
  a81 = a75 + a80;
  a82 = arg[3][48];
  a83 = a9 * a82;
  a84 = arg[3][49];
  a85 = a12 * a84;
  a83 = a83 - a85;
  a85 = a0 + a83;
  a85 = a81 - a85;
  a85 = a61 * a85;
  a86 = arg[3][51];
  a87 = arg[3][32];
  a88 = cd_vsin(a68);
  a89 = a67 * a88;
  a89 = a87 + a89;
  a73 = cd_vsin(a73);
  a90 = a71 * a73;
  a90 = a89 + a90;
  a91 = cd_vsin(a78);
  a92 = a76 * a91;
  a93 = a90 + a92;
  a94 = a93 - a87;
  a95 = arg[0][15];
  a96 = a94 * a95;
  a97 = a93 - a89;
  a98 = arg[0][16];
  a99 = a97 * a98;
  a96 = a96 + a99;
  a99 = arg[0][17];
  a100 = a92 * a99;
  a96 = a96 + a100;
  a12 = a12 * a82;
  a9 = a9 * a84;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a96 = a96 + a9;
  a96 = a86 * a96;
  a85 = a85 - a96;
  a26 = a26 + a85;
  a26 = a26 / a27;
  a96 = a4 * a26;
  a96 = a3 + a96;
  a9 = cd_splat(2.0) * a96;
  a9 = a3 + a9;
  a100 = a4 * a3;
  a100 = a0 + a100;
  a101 = a4 * a23;
  a101 = a8 + a101;
  a102 = cd_vcos(a101);
  a103 = a102 * a10;
  a104 = cd_vsin(a101);
  a105 = a104 * a13;
  a103 = a103 - a105;
  a105 = a100 + a103;
  a105 = a105 - a15;
  a105 = a7 * a105;
  a106 = a4 * a25;
  a106 = a17 + a106;
  a107 = a104 * a10;
  a108 = a102 * a13;
  a107 = a107 + a108;
  a108 = a106 + a107;
  a108 = a108 - a20;
  a108 = a16 * a108;
  a105 = a105 + a108;
  a108 = -a105;
  a108 = cd_b2d(a6 < a108);
  a105 = a21 * a105;
  a109 = arg[2][2];
  a14 = a14 * a16;
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a18 = cd_vif0(a19, a18);
  a11 = a11 - a18;
  a11 = a109 + a11;
  a18 = a17 + a65;
  a58 = a58 - a18;
  a58 = a30 * a58;
  a18 = a46 - a31;
  a24 = a18 * a60;
  a46 = a46 - a35;
  a110 = a46 * a63;
  a24 = a24 + a110;
  a110 = a45 * a64;
  a24 = a24 + a110;
  a110 = a23 * a48;
  a110 = a25 + a110;
  a24 = a24 - a110;
  a24 = a51 * a24;
  a58 = a58 + a24;
  a48 = a48 * a58;
  a65 = a65 * a50;
  a48 = a48 - a65;
  a65 = arg[3][29];
  a43 = a43 - a8;
  a24 = arg[3][28];
  a43 = a43 - a24;
  a43 = a65 * a43;
  a110 = arg[3][30];
  a111 = a60 + a63;
  a112 = a111 + a64;
  a113 = a112 - a23;
  a113 = a110 * a113;
  a43 = a43 + a113;
  a48 = a48 + a43;
  a11 = a11 + a48;
  a48 = a17 + a12;
  a93 = a93 - a48;
  a93 = a61 * a93;
  a48 = a81 - a66;
  a113 = a48 * a95;
  a81 = a81 - a70;
  a114 = a81 * a98;
  a113 = a113 + a114;
  a114 = a80 * a99;
  a113 = a113 + a114;
  a114 = a23 * a83;
  a114 = a25 + a114;
  a113 = a113 - a114;
  a113 = a86 * a113;
  a93 = a93 + a113;
  a83 = a83 * a93;
  a12 = a12 * a85;
  a83 = a83 - a12;
  a12 = arg[3][60];
  a78 = a78 - a8;
  a113 = arg[3][59];
  a78 = a78 - a113;
  a78 = a12 * a78;
  a114 = arg[3][61];
  a115 = a95 + a98;
  a116 = a115 + a99;
  a117 = a116 - a23;
  a117 = a114 * a117;
  a78 = a78 + a117;
  a83 = a83 + a78;
  a11 = a11 + a83;
  a83 = arg[3][63];
  a11 = a11 / a83;
  a117 = a4 * a11;
  a117 = a23 + a117;
  a118 = a117 * a107;
  a118 = a96 - a118;
  a118 = a7 * a118;
  a119 = arg[2][1];
  a19 = cd_vif0(a19, a14);
  a19 = a119 + a19;
  a14 = arg[3][65];
  a120 = a27 * a14;
  a19 = a19 + a120;
  a19 = a19 + a58;
  a19 = a19 + a93;
  a19 = a19 / a27;
  a121 = a4 * a19;
  a121 = a25 + a121;
  a122 = a117 * a103;
  a122 = a121 + a122;
  a122 = a16 * a122;
  a118 = a118 + a122;
  a118 = a22 * a118;
  a105 = a105 + a118;
  a105 = -a105;
  a105 = cd_vfmax(a6, a105);
  a118 = a105 * a7;
  a122 = cd_vif0(a108, a118);
  a122 = a5 + a122;
  a122 = a122 + a29;
  a123 = a4 * a60;
  a123 = a33 + a123;
  a124 = cd_vcos(a123);
  a125 = a32 * a124;
  a125 = a31 + a125;
  a126 = a4 * a63;
  a126 = a37 + a126;
  a126 = a123 + a126;
  a127 = cd_vcos(a126);
  a128 = a36 * a127;
  a128 = a125 + a128;
  a129 = a4 * a64;
  a129 = a42 + a129;
  a129 = a126 + a129;
  a130 = cd_vcos(a129);
  a131 = a41 * a130;
  a132 = a128 + a131;
  a133 = a102 * a47;
  a134 = a104 * a49;
  a133 = a133 - a134;
  a134 = a100 + a133;
  a134 = a132 - a134;
  a134 = a30 * a134;
  a123 = cd_vsin(a123);
  a135 = a32 * a123;
  a135 = a52 + a135;
  a126 = cd_vsin(a126);
  a136 = a36 * a126;
  a136 = a135 + a136;
  a137 = cd_vsin(a129);
  a138 = a41 * a137;
  a139 = a136 + a138;
  a140 = a139 - a52;
  a141 = arg[1][0];
  a142 = arg[3][11];
  a143 = a142 * a53;
  a143 = a52 + a143;
  a144 = arg[3][12];
  a145 = a144 * a34;
  a143 = a143 + a145;
  a143 = a143 - a52;
  a145 = arg[3][5];
  a146 = a60 * a60;
  a147 = a142 * a34;
  a147 = a31 + a147;
  a148 = a144 * a53;
  a147 = a147 - a148;
  a147 = a147 - a31;
  a148 = a146 * a147;
  a148 = a28 + a148;
  a148 = a145 * a148;
  a148 = a143 * a148;
  a149 = a146 * a143;
  a149 = a14 + a149;
  a149 = a145 * a149;
  a149 = a147 * a149;
  a148 = a148 - a149;
  a149 = arg[3][13];
  a150 = a149 * a38;
  a150 = a54 + a150;
  a151 = arg[3][14];
  a152 = a151 * a39;
  a150 = a150 + a152;
  a152 = a150 - a52;
  a153 = arg[3][6];
  a146 = a146 * a32;
  a34 = a146 * a34;
  a34 = a28 + a34;
  a111 = a111 * a111;
  a154 = a149 * a39;
  a154 = a35 + a154;
  a155 = a151 * a38;
  a154 = a154 - a155;
  a155 = a154 - a35;
  a156 = a111 * a155;
  a156 = a34 + a156;
  a156 = a153 * a156;
  a157 = a152 * a156;
  a154 = a154 - a31;
  a146 = a146 * a53;
  a146 = a14 + a146;
  a150 = a150 - a54;
  a53 = a111 * a150;
  a53 = a146 + a53;
  a53 = a153 * a53;
  a158 = a154 * a53;
  a157 = a157 - a158;
  a148 = a148 + a157;
  a157 = arg[3][15];
  a158 = a157 * a56;
  a158 = a55 + a158;
  a159 = arg[3][16];
  a160 = a159 * a44;
  a158 = a158 + a160;
  a160 = a158 - a52;
  a161 = arg[3][7];
  a111 = a111 * a36;
  a39 = a111 * a39;
  a34 = a34 + a39;
  a112 = a112 * a112;
  a44 = a157 * a44;
  a44 = a40 + a44;
  a56 = a159 * a56;
  a44 = a44 - a56;
  a40 = a44 - a40;
  a56 = a112 * a40;
  a34 = a34 + a56;
  a34 = a161 * a34;
  a56 = a160 * a34;
  a39 = a44 - a31;
  a111 = a111 * a38;
  a146 = a146 + a111;
  a55 = a158 - a55;
  a112 = a112 * a55;
  a146 = a146 + a112;
  a146 = a161 * a146;
  a112 = a39 * a146;
  a56 = a56 - a112;
  a148 = a148 + a56;
  a56 = arg[3][22];
  a112 = a56 * a60;
  a148 = a148 + a112;
  a148 = a141 - a148;
  a18 = a18 * a58;
  a59 = a59 * a50;
  a18 = a18 - a59;
  a18 = a18 + a43;
  a148 = a148 - a18;
  a147 = a147 * a147;
  a143 = a143 * a143;
  a147 = a147 + a143;
  a147 = a145 * a147;
  a143 = arg[3][8];
  a147 = a147 + a143;
  a18 = a154 * a154;
  a59 = a152 * a152;
  a18 = a18 + a59;
  a18 = a153 * a18;
  a147 = a147 + a18;
  a18 = arg[3][9];
  a147 = a147 + a18;
  a59 = a39 * a39;
  a112 = a160 * a160;
  a59 = a59 + a112;
  a59 = a161 * a59;
  a147 = a147 + a59;
  a59 = arg[3][10];
  a147 = a147 + a59;
  a112 = arg[3][25];
  a147 = a147 + a112;
  a111 = a148 / a147;
  a154 = a154 * a155;
  a152 = a152 * a150;
  a154 = a154 + a152;
  a154 = a153 * a154;
  a154 = a154 + a18;
  a44 = a44 - a35;
  a35 = a39 * a44;
  a158 = a158 - a54;
  a54 = a160 * a158;
  a35 = a35 + a54;
  a35 = a161 * a35;
  a154 = a154 + a35;
  a154 = a154 + a59;
  a154 = a154 / a147;
  a35 = arg[1][1];
  a156 = a150 * a156;
  a53 = a155 * a53;
  a156 = a156 - a53;
  a53 = a158 * a34;
  a54 = a44 * a146;
  a53 = a53 - a54;
  a156 = a156 + a53;
  a53 = arg[3][23];
  a54 = a53 * a63;
  a156 = a156 + a54;
  a156 = a35 - a156;
  a46 = a46 * a58;
  a62 = a62 * a50;
  a46 = a46 - a62;
  a46 = a46 + a43;
  a156 = a156 - a46;
  a46 = a154 * a148;
  a156 = a156 - a46;
  a155 = a155 * a155;
  a150 = a150 * a150;
  a155 = a155 + a150;
  a155 = a153 * a155;
  a155 = a155 + a18;
  a150 = a44 * a44;
  a46 = a158 * a158;
  a150 = a150 + a46;
  a150 = a161 * a150;
  a155 = a155 + a150;
  a155 = a155 + a59;
  a150 = arg[3][26];
  a155 = a155 + a150;
  a46 = a154 * a154;
  a46 = a46 * a147;
  a155 = a155 - a46;
  a46 = a156 / a155;
  a44 = a44 * a40;
  a158 = a158 * a55;
  a44 = a44 + a158;
  a44 = a161 * a44;
  a44 = a44 + a59;
  a39 = a39 * a40;
  a160 = a160 * a55;
  a39 = a39 + a160;
  a39 = a161 * a39;
  a39 = a39 + a59;
  a39 = a39 / a147;
  a160 = a39 * a154;
  a160 = a160 * a147;
  a44 = a44 - a160;
  a44 = a44 / a155;
  a160 = arg[1][2];
  a34 = a55 * a34;
  a146 = a40 * a146;
  a34 = a34 - a146;
  a146 = arg[3][24];
  a158 = a146 * a64;
  a34 = a34 + a158;
  a34 = a160 - a34;
  a45 = a45 * a58;
  a57 = a57 * a50;
  a45 = a45 - a57;
  a45 = a45 + a43;
  a34 = a34 - a45;
  a148 = a39 * a148;
  a156 = a44 * a156;
  a148 = a148 + a156;
  a34 = a34 - a148;
  a40 = a40 * a40;
  a55 = a55 * a55;
  a40 = a40 + a55;
  a40 = a161 * a40;
  a40 = a40 + a59;
  a55 = arg[3][27];
  a40 = a40 + a55;
  a148 = a39 * a39;
  a148 = a148 * a147;
  a147 = a44 * a44;
  a147 = a147 * a155;
  a148 = a148 + a147;
  a40 = a40 - a148;
  a34 = a34 / a40;
  a44 = a44 * a34;
  a46 = a46 - a44;
  a154 = a154 * a46;
  a39 = a39 * a34;
  a154 = a154 + a39;
  a111 = a111 - a154;
  a154 = a4 * a111;
  a154 = a60 + a154;
  a39 = a140 * a154;
  a44 = a139 - a135;
  a40 = a4 * a46;
  a40 = a63 + a40;
  a148 = a44 * a40;
  a39 = a39 + a148;
  a148 = a4 * a34;
  a148 = a64 + a148;
  a147 = a138 * a148;
  a39 = a39 + a147;
  a147 = a104 * a47;
  a155 = a102 * a49;
  a147 = a147 + a155;
  a155 = a117 * a147;
  a155 = a96 - a155;
  a39 = a39 + a155;
  a39 = a51 * a39;
  a134 = a134 - a39;
  a122 = a122 + a134;
  a39 = a4 * a95;
  a39 = a68 + a39;
  a155 = cd_vcos(a39);
  a156 = a67 * a155;
  a156 = a66 + a156;
  a45 = a4 * a98;
  a45 = a72 + a45;
  a45 = a39 + a45;
  a43 = cd_vcos(a45);
  a57 = a71 * a43;
  a57 = a156 + a57;
  a50 = a4 * a99;
  a50 = a77 + a50;
  a50 = a45 + a50;
  a58 = cd_vcos(a50);
  a158 = a76 * a58;
  a62 = a57 + a158;
  a54 = a102 * a82;
  a152 = a104 * a84;
  a54 = a54 - a152;
  a100 = a100 + a54;
  a100 = a62 - a100;
  a100 = a61 * a100;
  a39 = cd_vsin(a39);
  a152 = a67 * a39;
  a152 = a87 + a152;
  a45 = cd_vsin(a45);
  a38 = a71 * a45;
  a38 = a152 + a38;
  a162 = cd_vsin(a50);
  a163 = a76 * a162;
  a164 = a38 + a163;
  a165 = a164 - a87;
  a166 = arg[1][3];
  a167 = arg[3][42];
  a168 = a167 * a88;
  a168 = a87 + a168;
  a169 = arg[3][43];
  a170 = a169 * a69;
  a168 = a168 + a170;
  a168 = a168 - a87;
  a170 = arg[3][36];
  a171 = a95 * a95;
  a172 = a167 * a69;
  a172 = a66 + a172;
  a173 = a169 * a88;
  a172 = a172 - a173;
  a172 = a172 - a66;
  a173 = a171 * a172;
  a173 = a28 + a173;
  a173 = a170 * a173;
  a173 = a168 * a173;
  a174 = a171 * a168;
  a174 = a14 + a174;
  a174 = a170 * a174;
  a174 = a172 * a174;
  a173 = a173 - a174;
  a174 = arg[3][44];
  a175 = a174 * a73;
  a175 = a89 + a175;
  a176 = arg[3][45];
  a177 = a176 * a74;
  a175 = a175 + a177;
  a177 = a175 - a87;
  a178 = arg[3][37];
  a171 = a171 * a67;
  a69 = a171 * a69;
  a69 = a28 + a69;
  a115 = a115 * a115;
  a179 = a174 * a74;
  a179 = a70 + a179;
  a180 = a176 * a73;
  a179 = a179 - a180;
  a180 = a179 - a70;
  a181 = a115 * a180;
  a181 = a69 + a181;
  a181 = a178 * a181;
  a182 = a177 * a181;
  a179 = a179 - a66;
  a171 = a171 * a88;
  a171 = a14 + a171;
  a175 = a175 - a89;
  a88 = a115 * a175;
  a88 = a171 + a88;
  a88 = a178 * a88;
  a183 = a179 * a88;
  a182 = a182 - a183;
  a173 = a173 + a182;
  a182 = arg[3][46];
  a183 = a182 * a91;
  a183 = a90 + a183;
  a184 = arg[3][47];
  a185 = a184 * a79;
  a183 = a183 + a185;
  a185 = a183 - a87;
  a186 = arg[3][38];
  a115 = a115 * a71;
  a74 = a115 * a74;
  a69 = a69 + a74;
  a116 = a116 * a116;
  a79 = a182 * a79;
  a79 = a75 + a79;
  a91 = a184 * a91;
  a79 = a79 - a91;
  a75 = a79 - a75;
  a91 = a116 * a75;
  a69 = a69 + a91;
  a69 = a186 * a69;
  a91 = a185 * a69;
  a74 = a79 - a66;
  a115 = a115 * a73;
  a171 = a171 + a115;
  a90 = a183 - a90;
  a116 = a116 * a90;
  a171 = a171 + a116;
  a171 = a186 * a171;
  a116 = a74 * a171;
  a91 = a91 - a116;
  a173 = a173 + a91;
  a91 = arg[3][53];
  a116 = a91 * a95;
  a173 = a173 + a116;
  a173 = a166 - a173;
  a48 = a48 * a93;
  a94 = a94 * a85;
  a48 = a48 - a94;
  a48 = a48 + a78;
  a173 = a173 - a48;
  a172 = a172 * a172;
  a168 = a168 * a168;
  a172 = a172 + a168;
  a172 = a170 * a172;
  a168 = arg[3][39];
  a172 = a172 + a168;
  a48 = a179 * a179;
  a94 = a177 * a177;
  a48 = a48 + a94;
  a48 = a178 * a48;
  a172 = a172 + a48;
  a48 = arg[3][40];
  a172 = a172 + a48;
  a94 = a74 * a74;
  a116 = a185 * a185;
  a94 = a94 + a116;
  a94 = a186 * a94;
  a172 = a172 + a94;
  a94 = arg[3][41];
  a172 = a172 + a94;
  a116 = arg[3][56];
  a172 = a172 + a116;
  a115 = a173 / a172;
  a179 = a179 * a180;
  a177 = a177 * a175;
  a179 = a179 + a177;
  a179 = a178 * a179;
  a179 = a179 + a48;
  a79 = a79 - a70;
  a70 = a74 * a79;
  a183 = a183 - a89;
  a89 = a185 * a183;
  a70 = a70 + a89;
  a70 = a186 * a70;
  a179 = a179 + a70;
  a179 = a179 + a94;
  a179 = a179 / a172;
  a70 = arg[1][4];
  a181 = a175 * a181;
  a88 = a180 * a88;
  a181 = a181 - a88;
  a88 = a183 * a69;
  a89 = a79 * a171;
  a88 = a88 - a89;
  a181 = a181 + a88;
  a88 = arg[3][54];
  a89 = a88 * a98;
  a181 = a181 + a89;
  a181 = a70 - a181;
  a81 = a81 * a93;
  a97 = a97 * a85;
  a81 = a81 - a97;
  a81 = a81 + a78;
  a181 = a181 - a81;
  a81 = a179 * a173;
  a181 = a181 - a81;
  a180 = a180 * a180;
  a175 = a175 * a175;
  a180 = a180 + a175;
  a180 = a178 * a180;
  a180 = a180 + a48;
  a175 = a79 * a79;
  a81 = a183 * a183;
  a175 = a175 + a81;
  a175 = a186 * a175;
  a180 = a180 + a175;
  a180 = a180 + a94;
  a175 = arg[3][57];
  a180 = a180 + a175;
  a81 = a179 * a179;
  a81 = a81 * a172;
  a180 = a180 - a81;
  a81 = a181 / a180;
  a79 = a79 * a75;
  a183 = a183 * a90;
  a79 = a79 + a183;
  a79 = a186 * a79;
  a79 = a79 + a94;
  a74 = a74 * a75;
  a185 = a185 * a90;
  a74 = a74 + a185;
  a74 = a186 * a74;
  a74 = a74 + a94;
  a74 = a74 / a172;
  a185 = a74 * a179;
  a185 = a185 * a172;
  a79 = a79 - a185;
  a79 = a79 / a180;
  a185 = arg[1][5];
  a69 = a90 * a69;
  a171 = a75 * a171;
  a69 = a69 - a171;
  a171 = arg[3][55];
  a183 = a171 * a99;
  a69 = a69 + a183;
  a69 = a185 - a69;
  a80 = a80 * a93;
  a92 = a92 * a85;
  a80 = a80 - a92;
  a80 = a80 + a78;
  a69 = a69 - a80;
  a173 = a74 * a173;
  a181 = a79 * a181;
  a173 = a173 + a181;
  a69 = a69 - a173;
  a75 = a75 * a75;
  a90 = a90 * a90;
  a75 = a75 + a90;
  a75 = a186 * a75;
  a75 = a75 + a94;
  a90 = arg[3][58];
  a75 = a75 + a90;
  a173 = a74 * a74;
  a173 = a173 * a172;
  a172 = a79 * a79;
  a172 = a172 * a180;
  a173 = a173 + a172;
  a75 = a75 - a173;
  a69 = a69 / a75;
  a79 = a79 * a69;
  a81 = a81 - a79;
  a179 = a179 * a81;
  a74 = a74 * a69;
  a179 = a179 + a74;
  a115 = a115 - a179;
  a179 = a4 * a115;
  a179 = a95 + a179;
  a74 = a165 * a179;
  a79 = a164 - a152;
  a75 = a4 * a81;
  a75 = a98 + a75;
  a173 = a79 * a75;
  a74 = a74 + a173;
  a173 = a4 * a69;
  a173 = a99 + a173;
  a172 = a163 * a173;
  a74 = a74 + a172;
  a104 = a104 * a82;
  a102 = a102 * a84;
  a104 = a104 + a102;
  a102 = a117 * a104;
  a102 = a96 - a102;
  a74 = a74 + a102;
  a74 = a86 * a74;
  a100 = a100 - a74;
  a122 = a122 + a100;
  a122 = a122 / a27;
  a74 = a4 * a122;
  a74 = a3 + a74;
  a102 = cd_splat(2.0) * a74;
  a9 = a9 + a102;
  a96 = a4 * a96;
  a96 = a0 + a96;
  a102 = a4 * a117;
  a102 = a8 + a102;
  a172 = cd_vcos(a102);
  a180 = a172 * a10;
  a181 = cd_vsin(a102);
  a80 = a181 * a13;
  a180 = a180 - a80;
  a80 = a96 + a180;
  a80 = a80 - a15;
  a80 = a7 * a80;
  a78 = a4 * a121;
  a78 = a17 + a78;
  a92 = a181 * a10;
  a85 = a172 * a13;
  a92 = a92 + a85;
  a85 = a78 + a92;
  a85 = a85 - a20;
  a85 = a16 * a85;
  a80 = a80 + a85;
  a85 = -a80;
  a85 = cd_b2d(a6 < a85);
  a80 = a21 * a80;
  a105 = a105 * a16;
  a103 = a103 * a105;
  a103 = cd_vif0(a108, a103);
  a107 = a107 * a118;
  a107 = cd_vif0(a108, a107);
  a103 = a103 - a107;
  a103 = a109 + a103;
  a107 = a106 + a147;
  a139 = a139 - a107;
  a139 = a30 * a139;
  a107 = a132 - a31;
  a118 = a107 * a154;
  a132 = a132 - a125;
  a93 = a132 * a40;
  a118 = a118 + a93;
  a93 = a131 * a148;
  a118 = a118 + a93;
  a93 = a117 * a133;
  a93 = a121 + a93;
  a118 = a118 - a93;
  a118 = a51 * a118;
  a139 = a139 + a118;
  a133 = a133 * a139;
  a147 = a147 * a134;
  a133 = a133 - a147;
  a129 = a129 - a101;
  a129 = a129 - a24;
  a129 = a65 * a129;
  a147 = a154 + a40;
  a118 = a147 + a148;
  a93 = a118 - a117;
  a93 = a110 * a93;
  a129 = a129 + a93;
  a133 = a133 + a129;
  a103 = a103 + a133;
  a106 = a106 + a104;
  a164 = a164 - a106;
  a164 = a61 * a164;
  a106 = a62 - a66;
  a133 = a106 * a179;
  a62 = a62 - a156;
  a93 = a62 * a75;
  a133 = a133 + a93;
  a93 = a158 * a173;
  a133 = a133 + a93;
  a93 = a117 * a54;
  a93 = a121 + a93;
  a133 = a133 - a93;
  a133 = a86 * a133;
  a164 = a164 + a133;
  a54 = a54 * a164;
  a104 = a104 * a100;
  a54 = a54 - a104;
  a50 = a50 - a101;
  a50 = a50 - a113;
  a50 = a12 * a50;
  a101 = a179 + a75;
  a104 = a101 + a173;
  a133 = a104 - a117;
  a133 = a114 * a133;
  a50 = a50 + a133;
  a54 = a54 + a50;
  a103 = a103 + a54;
  a103 = a103 / a83;
  a54 = a4 * a103;
  a54 = a23 + a54;
  a133 = a54 * a92;
  a133 = a74 - a133;
  a133 = a7 * a133;
  a108 = cd_vif0(a108, a105);
  a108 = a119 + a108;
  a108 = a108 + a120;
  a108 = a108 + a139;
  a108 = a108 + a164;
  a108 = a108 / a27;
  a105 = a4 * a108;
  a105 = a25 + a105;
  a93 = a54 * a180;
  a93 = a105 + a93;
  a93 = a16 * a93;
  a133 = a133 + a93;
  a133 = a22 * a133;
  a80 = a80 + a133;
  a80 = -a80;
  a80 = cd_vfmax(a6, a80);
  a133 = a80 * a7;
  a93 = cd_vif0(a85, a133);
  a93 = a5 + a93;
  a93 = a93 + a29;
  a183 = a4 * a154;
  a183 = a33 + a183;
  a97 = cd_vcos(a183);
  a89 = a32 * a97;
  a89 = a31 + a89;
  a177 = a4 * a40;
  a177 = a37 + a177;
  a177 = a183 + a177;
  a73 = cd_vcos(a177);
  a187 = a36 * a73;
  a187 = a89 + a187;
  a188 = a4 * a148;
  a188 = a42 + a188;
  a188 = a177 + a188;
  a189 = cd_vcos(a188);
  a190 = a41 * a189;
  a191 = a187 + a190;
  a192 = a172 * a47;
  a193 = a181 * a49;
  a192 = a192 - a193;
  a193 = a96 + a192;
  a193 = a191 - a193;
  a193 = a30 * a193;
  a183 = cd_vsin(a183);
  a194 = a32 * a183;
  a194 = a52 + a194;
  a177 = cd_vsin(a177);
  a195 = a36 * a177;
  a195 = a194 + a195;
  a196 = cd_vsin(a188);
  a197 = a41 * a196;
  a198 = a195 + a197;
  a199 = a198 - a52;
  a200 = a142 * a123;
  a200 = a52 + a200;
  a201 = a144 * a124;
  a200 = a200 + a201;
  a200 = a200 - a52;
  a201 = a154 * a154;
  a202 = a142 * a124;
  a202 = a31 + a202;
  a203 = a144 * a123;
  a202 = a202 - a203;
  a202 = a202 - a31;
  a203 = a201 * a202;
  a203 = a28 + a203;
  a203 = a145 * a203;
  a203 = a200 * a203;
  a204 = a201 * a200;
  a204 = a14 + a204;
  a204 = a145 * a204;
  a204 = a202 * a204;
  a203 = a203 - a204;
  a204 = a149 * a126;
  a204 = a135 + a204;
  a205 = a151 * a127;
  a204 = a204 + a205;
  a205 = a204 - a52;
  a201 = a201 * a32;
  a124 = a201 * a124;
  a124 = a28 + a124;
  a147 = a147 * a147;
  a206 = a149 * a127;
  a206 = a125 + a206;
  a207 = a151 * a126;
  a206 = a206 - a207;
  a207 = a206 - a125;
  a208 = a147 * a207;
  a208 = a124 + a208;
  a208 = a153 * a208;
  a209 = a205 * a208;
  a206 = a206 - a31;
  a201 = a201 * a123;
  a201 = a14 + a201;
  a204 = a204 - a135;
  a123 = a147 * a204;
  a123 = a201 + a123;
  a123 = a153 * a123;
  a210 = a206 * a123;
  a209 = a209 - a210;
  a203 = a203 + a209;
  a209 = a157 * a137;
  a209 = a136 + a209;
  a210 = a159 * a130;
  a209 = a209 + a210;
  a210 = a209 - a52;
  a147 = a147 * a36;
  a127 = a147 * a127;
  a124 = a124 + a127;
  a118 = a118 * a118;
  a130 = a157 * a130;
  a130 = a128 + a130;
  a137 = a159 * a137;
  a130 = a130 - a137;
  a128 = a130 - a128;
  a137 = a118 * a128;
  a124 = a124 + a137;
  a124 = a161 * a124;
  a137 = a210 * a124;
  a127 = a130 - a31;
  a147 = a147 * a126;
  a201 = a201 + a147;
  a136 = a209 - a136;
  a118 = a118 * a136;
  a201 = a201 + a118;
  a201 = a161 * a201;
  a118 = a127 * a201;
  a137 = a137 - a118;
  a203 = a203 + a137;
  a137 = a56 * a154;
  a203 = a203 + a137;
  a203 = a141 - a203;
  a107 = a107 * a139;
  a140 = a140 * a134;
  a107 = a107 - a140;
  a107 = a107 + a129;
  a203 = a203 - a107;
  a202 = a202 * a202;
  a200 = a200 * a200;
  a202 = a202 + a200;
  a202 = a145 * a202;
  a202 = a202 + a143;
  a200 = a206 * a206;
  a107 = a205 * a205;
  a200 = a200 + a107;
  a200 = a153 * a200;
  a202 = a202 + a200;
  a202 = a202 + a18;
  a200 = a127 * a127;
  a107 = a210 * a210;
  a200 = a200 + a107;
  a200 = a161 * a200;
  a202 = a202 + a200;
  a202 = a202 + a59;
  a202 = a202 + a112;
  a200 = a203 / a202;
  a206 = a206 * a207;
  a205 = a205 * a204;
  a206 = a206 + a205;
  a206 = a153 * a206;
  a206 = a206 + a18;
  a130 = a130 - a125;
  a125 = a127 * a130;
  a209 = a209 - a135;
  a135 = a210 * a209;
  a125 = a125 + a135;
  a125 = a161 * a125;
  a206 = a206 + a125;
  a206 = a206 + a59;
  a206 = a206 / a202;
  a208 = a204 * a208;
  a123 = a207 * a123;
  a208 = a208 - a123;
  a123 = a209 * a124;
  a125 = a130 * a201;
  a123 = a123 - a125;
  a208 = a208 + a123;
  a123 = a53 * a40;
  a208 = a208 + a123;
  a208 = a35 - a208;
  a132 = a132 * a139;
  a44 = a44 * a134;
  a132 = a132 - a44;
  a132 = a132 + a129;
  a208 = a208 - a132;
  a132 = a206 * a203;
  a208 = a208 - a132;
  a207 = a207 * a207;
  a204 = a204 * a204;
  a207 = a207 + a204;
  a207 = a153 * a207;
  a207 = a207 + a18;
  a204 = a130 * a130;
  a132 = a209 * a209;
  a204 = a204 + a132;
  a204 = a161 * a204;
  a207 = a207 + a204;
  a207 = a207 + a59;
  a207 = a207 + a150;
  a204 = a206 * a206;
  a204 = a204 * a202;
  a207 = a207 - a204;
  a204 = a208 / a207;
  a130 = a130 * a128;
  a209 = a209 * a136;
  a130 = a130 + a209;
  a130 = a161 * a130;
  a130 = a130 + a59;
  a127 = a127 * a128;
  a210 = a210 * a136;
  a127 = a127 + a210;
  a127 = a161 * a127;
  a127 = a127 + a59;
  a127 = a127 / a202;
  a210 = a127 * a206;
  a210 = a210 * a202;
  a130 = a130 - a210;
  a130 = a130 / a207;
  a124 = a136 * a124;
  a201 = a128 * a201;
  a124 = a124 - a201;
  a201 = a146 * a148;
  a124 = a124 + a201;
  a124 = a160 - a124;
  a131 = a131 * a139;
  a138 = a138 * a134;
  a131 = a131 - a138;
  a131 = a131 + a129;
  a124 = a124 - a131;
  a203 = a127 * a203;
  a208 = a130 * a208;
  a203 = a203 + a208;
  a124 = a124 - a203;
  a128 = a128 * a128;
  a136 = a136 * a136;
  a128 = a128 + a136;
  a128 = a161 * a128;
  a128 = a128 + a59;
  a128 = a128 + a55;
  a136 = a127 * a127;
  a136 = a136 * a202;
  a202 = a130 * a130;
  a202 = a202 * a207;
  a136 = a136 + a202;
  a128 = a128 - a136;
  a124 = a124 / a128;
  a130 = a130 * a124;
  a204 = a204 - a130;
  a206 = a206 * a204;
  a127 = a127 * a124;
  a206 = a206 + a127;
  a200 = a200 - a206;
  a206 = a4 * a200;
  a206 = a60 + a206;
  a127 = a199 * a206;
  a130 = a198 - a194;
  a128 = a4 * a204;
  a128 = a63 + a128;
  a136 = a130 * a128;
  a127 = a127 + a136;
  a136 = a4 * a124;
  a136 = a64 + a136;
  a202 = a197 * a136;
  a127 = a127 + a202;
  a202 = a181 * a47;
  a207 = a172 * a49;
  a202 = a202 + a207;
  a207 = a54 * a202;
  a207 = a74 - a207;
  a127 = a127 + a207;
  a127 = a51 * a127;
  a193 = a193 - a127;
  a93 = a93 + a193;
  a127 = a4 * a179;
  a127 = a68 + a127;
  a207 = cd_vcos(a127);
  a203 = a67 * a207;
  a203 = a66 + a203;
  a208 = a4 * a75;
  a208 = a72 + a208;
  a208 = a127 + a208;
  a131 = cd_vcos(a208);
  a129 = a71 * a131;
  a129 = a203 + a129;
  a138 = a4 * a173;
  a138 = a77 + a138;
  a138 = a208 + a138;
  a134 = cd_vcos(a138);
  a139 = a76 * a134;
  a201 = a129 + a139;
  a210 = a172 * a82;
  a209 = a181 * a84;
  a210 = a210 - a209;
  a96 = a96 + a210;
  a96 = a201 - a96;
  a96 = a61 * a96;
  a127 = cd_vsin(a127);
  a209 = a67 * a127;
  a209 = a87 + a209;
  a208 = cd_vsin(a208);
  a132 = a71 * a208;
  a132 = a209 + a132;
  a44 = cd_vsin(a138);
  a123 = a76 * a44;
  a125 = a132 + a123;
  a135 = a125 - a87;
  a205 = a167 * a39;
  a205 = a87 + a205;
  a107 = a169 * a155;
  a205 = a205 + a107;
  a205 = a205 - a87;
  a107 = a179 * a179;
  a140 = a167 * a155;
  a140 = a66 + a140;
  a137 = a169 * a39;
  a140 = a140 - a137;
  a140 = a140 - a66;
  a137 = a107 * a140;
  a137 = a28 + a137;
  a137 = a170 * a137;
  a137 = a205 * a137;
  a118 = a107 * a205;
  a118 = a14 + a118;
  a118 = a170 * a118;
  a118 = a140 * a118;
  a137 = a137 - a118;
  a118 = a174 * a45;
  a118 = a152 + a118;
  a147 = a176 * a43;
  a118 = a118 + a147;
  a147 = a118 - a87;
  a107 = a107 * a67;
  a155 = a107 * a155;
  a155 = a28 + a155;
  a101 = a101 * a101;
  a126 = a174 * a43;
  a126 = a156 + a126;
  a211 = a176 * a45;
  a126 = a126 - a211;
  a211 = a126 - a156;
  a212 = a101 * a211;
  a212 = a155 + a212;
  a212 = a178 * a212;
  a213 = a147 * a212;
  a126 = a126 - a66;
  a107 = a107 * a39;
  a107 = a14 + a107;
  a118 = a118 - a152;
  a39 = a101 * a118;
  a39 = a107 + a39;
  a39 = a178 * a39;
  a214 = a126 * a39;
  a213 = a213 - a214;
  a137 = a137 + a213;
  a213 = a182 * a162;
  a213 = a38 + a213;
  a214 = a184 * a58;
  a213 = a213 + a214;
  a214 = a213 - a87;
  a101 = a101 * a71;
  a43 = a101 * a43;
  a155 = a155 + a43;
  a104 = a104 * a104;
  a58 = a182 * a58;
  a58 = a57 + a58;
  a162 = a184 * a162;
  a58 = a58 - a162;
  a57 = a58 - a57;
  a162 = a104 * a57;
  a155 = a155 + a162;
  a155 = a186 * a155;
  a162 = a214 * a155;
  a43 = a58 - a66;
  a101 = a101 * a45;
  a107 = a107 + a101;
  a38 = a213 - a38;
  a104 = a104 * a38;
  a107 = a107 + a104;
  a107 = a186 * a107;
  a104 = a43 * a107;
  a162 = a162 - a104;
  a137 = a137 + a162;
  a162 = a91 * a179;
  a137 = a137 + a162;
  a137 = a166 - a137;
  a106 = a106 * a164;
  a165 = a165 * a100;
  a106 = a106 - a165;
  a106 = a106 + a50;
  a137 = a137 - a106;
  a140 = a140 * a140;
  a205 = a205 * a205;
  a140 = a140 + a205;
  a140 = a170 * a140;
  a140 = a140 + a168;
  a205 = a126 * a126;
  a106 = a147 * a147;
  a205 = a205 + a106;
  a205 = a178 * a205;
  a140 = a140 + a205;
  a140 = a140 + a48;
  a205 = a43 * a43;
  a106 = a214 * a214;
  a205 = a205 + a106;
  a205 = a186 * a205;
  a140 = a140 + a205;
  a140 = a140 + a94;
  a140 = a140 + a116;
  a205 = a137 / a140;
  a126 = a126 * a211;
  a147 = a147 * a118;
  a126 = a126 + a147;
  a126 = a178 * a126;
  a126 = a126 + a48;
  a58 = a58 - a156;
  a156 = a43 * a58;
  a213 = a213 - a152;
  a152 = a214 * a213;
  a156 = a156 + a152;
  a156 = a186 * a156;
  a126 = a126 + a156;
  a126 = a126 + a94;
  a126 = a126 / a140;
  a212 = a118 * a212;
  a39 = a211 * a39;
  a212 = a212 - a39;
  a39 = a213 * a155;
  a156 = a58 * a107;
  a39 = a39 - a156;
  a212 = a212 + a39;
  a39 = a88 * a75;
  a212 = a212 + a39;
  a212 = a70 - a212;
  a62 = a62 * a164;
  a79 = a79 * a100;
  a62 = a62 - a79;
  a62 = a62 + a50;
  a212 = a212 - a62;
  a62 = a126 * a137;
  a212 = a212 - a62;
  a211 = a211 * a211;
  a118 = a118 * a118;
  a211 = a211 + a118;
  a211 = a178 * a211;
  a211 = a211 + a48;
  a118 = a58 * a58;
  a62 = a213 * a213;
  a118 = a118 + a62;
  a118 = a186 * a118;
  a211 = a211 + a118;
  a211 = a211 + a94;
  a211 = a211 + a175;
  a118 = a126 * a126;
  a118 = a118 * a140;
  a211 = a211 - a118;
  a118 = a212 / a211;
  a58 = a58 * a57;
  a213 = a213 * a38;
  a58 = a58 + a213;
  a58 = a186 * a58;
  a58 = a58 + a94;
  a43 = a43 * a57;
  a214 = a214 * a38;
  a43 = a43 + a214;
  a43 = a186 * a43;
  a43 = a43 + a94;
  a43 = a43 / a140;
  a214 = a43 * a126;
  a214 = a214 * a140;
  a58 = a58 - a214;
  a58 = a58 / a211;
  a155 = a38 * a155;
  a107 = a57 * a107;
  a155 = a155 - a107;
  a107 = a171 * a173;
  a155 = a155 + a107;
  a155 = a185 - a155;
  a158 = a158 * a164;
  a163 = a163 * a100;
  a158 = a158 - a163;
  a158 = a158 + a50;
  a155 = a155 - a158;
  a137 = a43 * a137;
  a212 = a58 * a212;
  a137 = a137 + a212;
  a155 = a155 - a137;
  a57 = a57 * a57;
  a38 = a38 * a38;
  a57 = a57 + a38;
  a57 = a186 * a57;
  a57 = a57 + a94;
  a57 = a57 + a90;
  a38 = a43 * a43;
  a38 = a38 * a140;
  a140 = a58 * a58;
  a140 = a140 * a211;
  a38 = a38 + a140;
  a57 = a57 - a38;
  a155 = a155 / a57;
  a58 = a58 * a155;
  a118 = a118 - a58;
  a126 = a126 * a118;
  a43 = a43 * a155;
  a126 = a126 + a43;
  a205 = a205 - a126;
  a126 = a4 * a205;
  a126 = a95 + a126;
  a43 = a135 * a126;
  a58 = a125 - a209;
  a57 = a4 * a118;
  a57 = a98 + a57;
  a38 = a58 * a57;
  a43 = a43 + a38;
  a4 = a4 * a155;
  a4 = a99 + a4;
  a38 = a123 * a4;
  a43 = a43 + a38;
  a181 = a181 * a82;
  a172 = a172 * a84;
  a181 = a181 + a172;
  a172 = a54 * a181;
  a172 = a74 - a172;
  a43 = a43 + a172;
  a43 = a86 * a43;
  a96 = a96 - a43;
  a93 = a93 + a96;
  a93 = a93 / a27;
  a43 = a1 * a93;
  a43 = a3 + a43;
  a9 = a9 + a43;
  a9 = a2 * a9;
  a9 = a0 + a9;
  res[0][0] = a9;
  a121 = cd_splat(2.0) * a121;
  a121 = a25 + a121;
  a9 = cd_splat(2.0) * a105;
  a121 = a121 + a9;
  a80 = a80 * a16;
  a9 = cd_vif0(a85, a80);
  a9 = a119 + a9;
  a9 = a9 + a120;
  a172 = a78 + a202;
  a198 = a198 - a172;
  a198 = a30 * a198;
  a172 = a191 - a31;
  a38 = a172 * a206;
  a191 = a191 - a89;
  a140 = a191 * a128;
  a38 = a38 + a140;
  a140 = a190 * a136;
  a38 = a38 + a140;
  a140 = a54 * a192;
  a140 = a105 + a140;
  a38 = a38 - a140;
  a38 = a51 * a38;
  a198 = a198 + a38;
  a9 = a9 + a198;
  a78 = a78 + a181;
  a125 = a125 - a78;
  a125 = a61 * a125;
  a78 = a201 - a66;
  a38 = a78 * a126;
  a201 = a201 - a203;
  a140 = a201 * a57;
  a38 = a38 + a140;
  a140 = a139 * a4;
  a38 = a38 + a140;
  a140 = a54 * a210;
  a140 = a105 + a140;
  a38 = a38 - a140;
  a38 = a86 * a38;
  a125 = a125 + a38;
  a9 = a9 + a125;
  a9 = a9 / a27;
  a38 = a1 * a9;
  a38 = a25 + a38;
  a121 = a121 + a38;
  a121 = a2 * a121;
  a121 = a17 + a121;
  res[0][1] = a121;
  a117 = cd_splat(2.0) * a117;
  a117 = a23 + a117;
  a121 = cd_splat(2.0) * a54;
  a117 = a117 + a121;
  a180 = a180 * a80;
  a180 = cd_vif0(a85, a180);
  a92 = a92 * a133;
  a85 = cd_vif0(a85, a92);
  a180 = a180 - a85;
  a180 = a109 + a180;
  a192 = a192 * a198;
  a202 = a202 * a193;
  a192 = a192 - a202;
  a188 = a188 - a102;
  a188 = a188 - a24;
  a188 = a65 * a188;
  a202 = a206 + a128;
  a85 = a202 + a136;
  a92 = a85 - a54;
  a92 = a110 * a92;
  a188 = a188 + a92;
  a192 = a192 + a188;
  a180 = a180 + a192;
  a210 = a210 * a125;
  a181 = a181 * a96;
  a210 = a210 - a181;
  a138 = a138 - a102;
  a138 = a138 - a113;
  a138 = a12 * a138;
  a102 = a126 + a57;
  a181 = a102 + a4;
  a192 = a181 - a54;
  a192 = a114 * a192;
  a138 = a138 + a192;
  a210 = a210 + a138;
  a180 = a180 + a210;
  a180 = a180 / a83;
  a210 = a1 * a180;
  a210 = a23 + a210;
  a117 = a117 + a210;
  a117 = a2 * a117;
  a117 = a8 + a117;
  res[0][2] = a117;
  a154 = cd_splat(2.0) * a154;
  a154 = a60 + a154;
  a117 = cd_splat(2.0) * a206;
  a154 = a154 + a117;
  a117 = a142 * a183;
  a117 = a52 + a117;
  a192 = a144 * a97;
  a117 = a117 + a192;
  a117 = a117 - a52;
  a192 = a206 * a206;
  a92 = a142 * a97;
  a92 = a31 + a92;
  a133 = a144 * a183;
  a92 = a92 - a133;
  a92 = a92 - a31;
  a133 = a192 * a92;
  a133 = a28 + a133;
  a133 = a145 * a133;
  a133 = a117 * a133;
  a80 = a192 * a117;
  a80 = a14 + a80;
  a80 = a145 * a80;
  a80 = a92 * a80;
  a133 = a133 - a80;
  a80 = a149 * a177;
  a80 = a194 + a80;
  a121 = a151 * a73;
  a80 = a80 + a121;
  a121 = a80 - a52;
  a192 = a192 * a32;
  a97 = a192 * a97;
  a97 = a28 + a97;
  a202 = a202 * a202;
  a140 = a149 * a73;
  a140 = a89 + a140;
  a211 = a151 * a177;
  a140 = a140 - a211;
  a211 = a140 - a89;
  a137 = a202 * a211;
  a137 = a97 + a137;
  a137 = a153 * a137;
  a212 = a121 * a137;
  a140 = a140 - a31;
  a192 = a192 * a183;
  a192 = a14 + a192;
  a80 = a80 - a194;
  a183 = a202 * a80;
  a183 = a192 + a183;
  a183 = a153 * a183;
  a158 = a140 * a183;
  a212 = a212 - a158;
  a133 = a133 + a212;
  a212 = a157 * a196;
  a212 = a195 + a212;
  a158 = a159 * a189;
  a212 = a212 + a158;
  a158 = a212 - a52;
  a202 = a202 * a36;
  a73 = a202 * a73;
  a97 = a97 + a73;
  a85 = a85 * a85;
  a189 = a157 * a189;
  a189 = a187 + a189;
  a196 = a159 * a196;
  a189 = a189 - a196;
  a187 = a189 - a187;
  a196 = a85 * a187;
  a97 = a97 + a196;
  a97 = a161 * a97;
  a196 = a158 * a97;
  a73 = a189 - a31;
  a202 = a202 * a177;
  a192 = a192 + a202;
  a195 = a212 - a195;
  a85 = a85 * a195;
  a192 = a192 + a85;
  a192 = a161 * a192;
  a85 = a73 * a192;
  a196 = a196 - a85;
  a133 = a133 + a196;
  a196 = a56 * a206;
  a133 = a133 + a196;
  a133 = a141 - a133;
  a172 = a172 * a198;
  a199 = a199 * a193;
  a172 = a172 - a199;
  a172 = a172 + a188;
  a133 = a133 - a172;
  a92 = a92 * a92;
  a117 = a117 * a117;
  a92 = a92 + a117;
  a92 = a145 * a92;
  a92 = a92 + a143;
  a117 = a140 * a140;
  a172 = a121 * a121;
  a117 = a117 + a172;
  a117 = a153 * a117;
  a92 = a92 + a117;
  a92 = a92 + a18;
  a117 = a73 * a73;
  a172 = a158 * a158;
  a117 = a117 + a172;
  a117 = a161 * a117;
  a92 = a92 + a117;
  a92 = a92 + a59;
  a92 = a92 + a112;
  a117 = a133 / a92;
  a140 = a140 * a211;
  a121 = a121 * a80;
  a140 = a140 + a121;
  a140 = a153 * a140;
  a140 = a140 + a18;
  a189 = a189 - a89;
  a89 = a73 * a189;
  a212 = a212 - a194;
  a194 = a158 * a212;
  a89 = a89 + a194;
  a89 = a161 * a89;
  a140 = a140 + a89;
  a140 = a140 + a59;
  a140 = a140 / a92;
  a137 = a80 * a137;
  a183 = a211 * a183;
  a137 = a137 - a183;
  a183 = a212 * a97;
  a89 = a189 * a192;
  a183 = a183 - a89;
  a137 = a137 + a183;
  a183 = a53 * a128;
  a137 = a137 + a183;
  a137 = a35 - a137;
  a191 = a191 * a198;
  a130 = a130 * a193;
  a191 = a191 - a130;
  a191 = a191 + a188;
  a137 = a137 - a191;
  a191 = a140 * a133;
  a137 = a137 - a191;
  a211 = a211 * a211;
  a80 = a80 * a80;
  a211 = a211 + a80;
  a211 = a153 * a211;
  a211 = a211 + a18;
  a80 = a189 * a189;
  a191 = a212 * a212;
  a80 = a80 + a191;
  a80 = a161 * a80;
  a211 = a211 + a80;
  a211 = a211 + a59;
  a211 = a211 + a150;
  a80 = a140 * a140;
  a80 = a80 * a92;
  a211 = a211 - a80;
  a80 = a137 / a211;
  a189 = a189 * a187;
  a212 = a212 * a195;
  a189 = a189 + a212;
  a189 = a161 * a189;
  a189 = a189 + a59;
  a73 = a73 * a187;
  a158 = a158 * a195;
  a73 = a73 + a158;
  a73 = a161 * a73;
  a73 = a73 + a59;
  a73 = a73 / a92;
  a158 = a73 * a140;
  a158 = a158 * a92;
  a189 = a189 - a158;
  a189 = a189 / a211;
  a97 = a195 * a97;
  a192 = a187 * a192;
  a97 = a97 - a192;
  a192 = a146 * a136;
  a97 = a97 + a192;
  a97 = a160 - a97;
  a190 = a190 * a198;
  a197 = a197 * a193;
  a190 = a190 - a197;
  a190 = a190 + a188;
  a97 = a97 - a190;
  a133 = a73 * a133;
  a137 = a189 * a137;
  a133 = a133 + a137;
  a97 = a97 - a133;
  a187 = a187 * a187;
  a195 = a195 * a195;
  a187 = a187 + a195;
  a187 = a161 * a187;
  a187 = a187 + a59;
  a187 = a187 + a55;
  a195 = a73 * a73;
  a195 = a195 * a92;
  a92 = a189 * a189;
  a92 = a92 * a211;
  a195 = a195 + a92;
  a187 = a187 - a195;
  a97 = a97 / a187;
  a189 = a189 * a97;
  a80 = a80 - a189;
  a140 = a140 * a80;
  a73 = a73 * a97;
  a140 = a140 + a73;
  a117 = a117 - a140;
  a140 = a1 * a117;
  a140 = a60 + a140;
  a154 = a154 + a140;
  a154 = a2 * a154;
  a154 = a33 + a154;
  res[0][3] = a154;
  a40 = cd_splat(2.0) * a40;
  a40 = a63 + a40;
  a154 = cd_splat(2.0) * a128;
  a40 = a40 + a154;
  a154 = a1 * a80;
  a154 = a63 + a154;
  a40 = a40 + a154;
  a40 = a2 * a40;
  a40 = a37 + a40;
  res[0][4] = a40;
  a148 = cd_splat(2.0) * a148;
  a148 = a64 + a148;
  a40 = cd_splat(2.0) * a136;
  a148 = a148 + a40;
  a40 = a1 * a97;
  a40 = a64 + a40;
  a148 = a148 + a40;
  a148 = a2 * a148;
  a148 = a42 + a148;
  res[0][5] = a148;
  a179 = cd_splat(2.0) * a179;
  a179 = a95 + a179;
  a148 = cd_splat(2.0) * a126;
  a179 = a179 + a148;
  a148 = a167 * a127;
  a148 = a87 + a148;
  a73 = a169 * a207;
  a148 = a148 + a73;
  a148 = a148 - a87;
  a73 = a126 * a126;
  a189 = a167 * a207;
  a189 = a66 + a189;
  a187 = a169 * a127;
  a189 = a189 - a187;
  a189 = a189 - a66;
  a187 = a73 * a189;
  a187 = a28 + a187;
  a187 = a170 * a187;
  a187 = a148 * a187;
  a195 = a73 * a148;
  a195 = a14 + a195;
  a195 = a170 * a195;
  a195 = a189 * a195;
  a187 = a187 - a195;
  a195 = a174 * a208;
  a195 = a209 + a195;
  a92 = a176 * a131;
  a195 = a195 + a92;
  a92 = a195 - a87;
  a73 = a73 * a67;
  a207 = a73 * a207;
  a207 = a28 + a207;
  a102 = a102 * a102;
  a211 = a174 * a131;
  a211 = a203 + a211;
  a133 = a176 * a208;
  a211 = a211 - a133;
  a133 = a211 - a203;
  a137 = a102 * a133;
  a137 = a207 + a137;
  a137 = a178 * a137;
  a190 = a92 * a137;
  a211 = a211 - a66;
  a73 = a73 * a127;
  a73 = a14 + a73;
  a195 = a195 - a209;
  a127 = a102 * a195;
  a127 = a73 + a127;
  a127 = a178 * a127;
  a188 = a211 * a127;
  a190 = a190 - a188;
  a187 = a187 + a190;
  a190 = a182 * a44;
  a190 = a132 + a190;
  a188 = a184 * a134;
  a190 = a190 + a188;
  a188 = a190 - a87;
  a102 = a102 * a71;
  a131 = a102 * a131;
  a207 = a207 + a131;
  a181 = a181 * a181;
  a134 = a182 * a134;
  a134 = a129 + a134;
  a44 = a184 * a44;
  a134 = a134 - a44;
  a129 = a134 - a129;
  a44 = a181 * a129;
  a207 = a207 + a44;
  a207 = a186 * a207;
  a44 = a188 * a207;
  a131 = a134 - a66;
  a102 = a102 * a208;
  a73 = a73 + a102;
  a132 = a190 - a132;
  a181 = a181 * a132;
  a73 = a73 + a181;
  a73 = a186 * a73;
  a181 = a131 * a73;
  a44 = a44 - a181;
  a187 = a187 + a44;
  a44 = a91 * a126;
  a187 = a187 + a44;
  a187 = a166 - a187;
  a78 = a78 * a125;
  a135 = a135 * a96;
  a78 = a78 - a135;
  a78 = a78 + a138;
  a187 = a187 - a78;
  a189 = a189 * a189;
  a148 = a148 * a148;
  a189 = a189 + a148;
  a189 = a170 * a189;
  a189 = a189 + a168;
  a148 = a211 * a211;
  a78 = a92 * a92;
  a148 = a148 + a78;
  a148 = a178 * a148;
  a189 = a189 + a148;
  a189 = a189 + a48;
  a148 = a131 * a131;
  a78 = a188 * a188;
  a148 = a148 + a78;
  a148 = a186 * a148;
  a189 = a189 + a148;
  a189 = a189 + a94;
  a189 = a189 + a116;
  a148 = a187 / a189;
  a211 = a211 * a133;
  a92 = a92 * a195;
  a211 = a211 + a92;
  a211 = a178 * a211;
  a211 = a211 + a48;
  a134 = a134 - a203;
  a203 = a131 * a134;
  a190 = a190 - a209;
  a209 = a188 * a190;
  a203 = a203 + a209;
  a203 = a186 * a203;
  a211 = a211 + a203;
  a211 = a211 + a94;
  a211 = a211 / a189;
  a137 = a195 * a137;
  a127 = a133 * a127;
  a137 = a137 - a127;
  a127 = a190 * a207;
  a203 = a134 * a73;
  a127 = a127 - a203;
  a137 = a137 + a127;
  a127 = a88 * a57;
  a137 = a137 + a127;
  a137 = a70 - a137;
  a201 = a201 * a125;
  a58 = a58 * a96;
  a201 = a201 - a58;
  a201 = a201 + a138;
  a137 = a137 - a201;
  a201 = a211 * a187;
  a137 = a137 - a201;
  a133 = a133 * a133;
  a195 = a195 * a195;
  a133 = a133 + a195;
  a133 = a178 * a133;
  a133 = a133 + a48;
  a195 = a134 * a134;
  a201 = a190 * a190;
  a195 = a195 + a201;
  a195 = a186 * a195;
  a133 = a133 + a195;
  a133 = a133 + a94;
  a133 = a133 + a175;
  a195 = a211 * a211;
  a195 = a195 * a189;
  a133 = a133 - a195;
  a195 = a137 / a133;
  a134 = a134 * a129;
  a190 = a190 * a132;
  a134 = a134 + a190;
  a134 = a186 * a134;
  a134 = a134 + a94;
  a131 = a131 * a129;
  a188 = a188 * a132;
  a131 = a131 + a188;
  a131 = a186 * a131;
  a131 = a131 + a94;
  a131 = a131 / a189;
  a188 = a131 * a211;
  a188 = a188 * a189;
  a134 = a134 - a188;
  a134 = a134 / a133;
  a207 = a132 * a207;
  a73 = a129 * a73;
  a207 = a207 - a73;
  a73 = a171 * a4;
  a207 = a207 + a73;
  a207 = a185 - a207;
  a139 = a139 * a125;
  a123 = a123 * a96;
  a139 = a139 - a123;
  a139 = a139 + a138;
  a207 = a207 - a139;
  a187 = a131 * a187;
  a137 = a134 * a137;
  a187 = a187 + a137;
  a207 = a207 - a187;
  a129 = a129 * a129;
  a132 = a132 * a132;
  a129 = a129 + a132;
  a129 = a186 * a129;
  a129 = a129 + a94;
  a129 = a129 + a90;
  a132 = a131 * a131;
  a132 = a132 * a189;
  a189 = a134 * a134;
  a189 = a189 * a133;
  a132 = a132 + a189;
  a129 = a129 - a132;
  a207 = a207 / a129;
  a134 = a134 * a207;
  a195 = a195 - a134;
  a211 = a211 * a195;
  a131 = a131 * a207;
  a211 = a211 + a131;
  a148 = a148 - a211;
  a211 = a1 * a148;
  a211 = a95 + a211;
  a179 = a179 + a211;
  a179 = a2 * a179;
  a179 = a68 + a179;
  res[0][6] = a179;
  a75 = cd_splat(2.0) * a75;
  a75 = a98 + a75;
  a179 = cd_splat(2.0) * a57;
  a75 = a75 + a179;
  a179 = a1 * a195;
  a179 = a98 + a179;
  a75 = a75 + a179;
  a75 = a2 * a75;
  a75 = a72 + a75;
  res[0][7] = a75;
  a173 = cd_splat(2.0) * a173;
  a173 = a99 + a173;
  a75 = cd_splat(2.0) * a4;
  a173 = a173 + a75;
  a75 = a1 * a207;
  a75 = a99 + a75;
  a173 = a173 + a75;
  a173 = a2 * a173;
  a173 = a77 + a173;
  res[0][8] = a173;
  a122 = cd_splat(2.0) * a122;
  a26 = a26 + a122;
  a93 = cd_splat(2.0) * a93;
  a26 = a26 + a93;
  a74 = a1 * a74;
  a0 = a0 + a74;
  a54 = a1 * a54;
  a8 = a8 + a54;
  a54 = cd_vcos(a8);
  a74 = a54 * a10;
  a93 = cd_vsin(a8);
  a122 = a93 * a13;
  a74 = a74 - a122;
  a122 = a0 + a74;
  a122 = a122 - a15;
  a122 = a7 * a122;
  a105 = a1 * a105;
  a17 = a17 + a105;
  a10 = a93 * a10;
  a13 = a54 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a122 = a122 + a13;
  a13 = -a122;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a122;
  a122 = a210 * a10;
  a122 = a43 - a122;
  a122 = a7 * a122;
  a20 = a210 * a74;
  a20 = a38 + a20;
  a20 = a16 * a20;
  a122 = a122 + a20;
  a22 = a22 * a122;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a206 = a1 * a206;
  a33 = a33 + a206;
  a206 = cd_vcos(a33);
  a29 = a32 * a206;
  a29 = a31 + a29;
  a128 = a1 * a128;
  a37 = a37 + a128;
  a37 = a33 + a37;
  a128 = cd_vcos(a37);
  a21 = a36 * a128;
  a21 = a29 + a21;
  a136 = a1 * a136;
  a42 = a42 + a136;
  a42 = a37 + a42;
  a136 = cd_vcos(a42);
  a22 = a41 * a136;
  a122 = a21 + a22;
  a20 = a54 * a47;
  a105 = a93 * a49;
  a20 = a20 - a105;
  a105 = a0 + a20;
  a105 = a122 - a105;
  a105 = a30 * a105;
  a33 = cd_vsin(a33);
  a15 = a32 * a33;
  a15 = a52 + a15;
  a37 = cd_vsin(a37);
  a173 = a36 * a37;
  a173 = a15 + a173;
  a131 = cd_vsin(a42);
  a41 = a41 * a131;
  a134 = a173 + a41;
  a129 = a134 - a52;
  a132 = a129 * a140;
  a189 = a134 - a15;
  a133 = a189 * a154;
  a132 = a132 + a133;
  a133 = a41 * a40;
  a132 = a132 + a133;
  a47 = a93 * a47;
  a49 = a54 * a49;
  a47 = a47 + a49;
  a49 = a210 * a47;
  a49 = a43 - a49;
  a132 = a132 + a49;
  a132 = a51 * a132;
  a105 = a105 - a132;
  a5 = a5 + a105;
  a126 = a1 * a126;
  a68 = a68 + a126;
  a126 = cd_vcos(a68);
  a132 = a67 * a126;
  a132 = a66 + a132;
  a57 = a1 * a57;
  a72 = a72 + a57;
  a72 = a68 + a72;
  a57 = cd_vcos(a72);
  a49 = a71 * a57;
  a49 = a132 + a49;
  a1 = a1 * a4;
  a77 = a77 + a1;
  a77 = a72 + a77;
  a1 = cd_vcos(a77);
  a4 = a76 * a1;
  a133 = a49 + a4;
  a187 = a54 * a82;
  a137 = a93 * a84;
  a187 = a187 - a137;
  a0 = a0 + a187;
  a0 = a133 - a0;
  a0 = a61 * a0;
  a68 = cd_vsin(a68);
  a137 = a67 * a68;
  a137 = a87 + a137;
  a72 = cd_vsin(a72);
  a139 = a71 * a72;
  a139 = a137 + a139;
  a138 = cd_vsin(a77);
  a76 = a76 * a138;
  a123 = a139 + a76;
  a96 = a123 - a87;
  a125 = a96 * a211;
  a73 = a123 - a137;
  a188 = a73 * a179;
  a125 = a125 + a188;
  a188 = a76 * a75;
  a125 = a125 + a188;
  a93 = a93 * a82;
  a54 = a54 * a84;
  a93 = a93 + a54;
  a54 = a210 * a93;
  a43 = a43 - a54;
  a125 = a125 + a43;
  a125 = a86 * a125;
  a0 = a0 - a125;
  a5 = a5 + a0;
  a5 = a5 / a27;
  a26 = a26 + a5;
  a26 = a2 * a26;
  a3 = a3 + a26;
  res[0][9] = a3;
  a108 = cd_splat(2.0) * a108;
  a19 = a19 + a108;
  a9 = cd_splat(2.0) * a9;
  a19 = a19 + a9;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a119 = a119 + a16;
  a119 = a119 + a120;
  a120 = a17 + a47;
  a134 = a134 - a120;
  a30 = a30 * a134;
  a134 = a122 - a31;
  a120 = a134 * a140;
  a122 = a122 - a29;
  a16 = a122 * a154;
  a120 = a120 + a16;
  a16 = a22 * a40;
  a120 = a120 + a16;
  a16 = a210 * a20;
  a16 = a38 + a16;
  a120 = a120 - a16;
  a51 = a51 * a120;
  a30 = a30 + a51;
  a119 = a119 + a30;
  a17 = a17 + a93;
  a123 = a123 - a17;
  a61 = a61 * a123;
  a123 = a133 - a66;
  a17 = a123 * a211;
  a133 = a133 - a132;
  a51 = a133 * a179;
  a17 = a17 + a51;
  a51 = a4 * a75;
  a17 = a17 + a51;
  a51 = a210 * a187;
  a38 = a38 + a51;
  a17 = a17 - a38;
  a86 = a86 * a17;
  a61 = a61 + a86;
  a119 = a119 + a61;
  a119 = a119 / a27;
  a19 = a19 + a119;
  a19 = a2 * a19;
  a25 = a25 + a19;
  res[0][10] = a25;
  a103 = cd_splat(2.0) * a103;
  a11 = a11 + a103;
  a180 = cd_splat(2.0) * a180;
  a11 = a11 + a180;
  a74 = a74 * a6;
  a74 = cd_vif0(a13, a74);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a74 = a74 - a13;
  a109 = a109 + a74;
  a20 = a20 * a30;
  a47 = a47 * a105;
  a20 = a20 - a47;
  a42 = a42 - a8;
  a42 = a42 - a24;
  a65 = a65 * a42;
  a42 = a140 + a154;
  a24 = a42 + a40;
  a47 = a24 - a210;
  a110 = a110 * a47;
  a65 = a65 + a110;
  a20 = a20 + a65;
  a109 = a109 + a20;
  a187 = a187 * a61;
  a93 = a93 * a0;
  a187 = a187 - a93;
  a77 = a77 - a8;
  a77 = a77 - a113;
  a12 = a12 * a77;
  a77 = a211 + a179;
  a113 = a77 + a75;
  a210 = a113 - a210;
  a114 = a114 * a210;
  a12 = a12 + a114;
  a187 = a187 + a12;
  a109 = a109 + a187;
  a109 = a109 / a83;
  a11 = a11 + a109;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][11] = a23;
  a200 = cd_splat(2.0) * a200;
  a111 = a111 + a200;
  a117 = cd_splat(2.0) * a117;
  a111 = a111 + a117;
  a117 = a142 * a33;
  a117 = a52 + a117;
  a200 = a144 * a206;
  a117 = a117 + a200;
  a117 = a117 - a52;
  a200 = a140 * a140;
  a142 = a142 * a206;
  a142 = a31 + a142;
  a144 = a144 * a33;
  a142 = a142 - a144;
  a142 = a142 - a31;
  a144 = a200 * a142;
  a144 = a28 + a144;
  a144 = a145 * a144;
  a144 = a117 * a144;
  a23 = a200 * a117;
  a23 = a14 + a23;
  a23 = a145 * a23;
  a23 = a142 * a23;
  a144 = a144 - a23;
  a23 = a149 * a37;
  a23 = a15 + a23;
  a11 = a151 * a128;
  a23 = a23 + a11;
  a11 = a23 - a52;
  a200 = a200 * a32;
  a206 = a200 * a206;
  a206 = a28 + a206;
  a42 = a42 * a42;
  a149 = a149 * a128;
  a149 = a29 + a149;
  a151 = a151 * a37;
  a149 = a149 - a151;
  a151 = a149 - a29;
  a32 = a42 * a151;
  a32 = a206 + a32;
  a32 = a153 * a32;
  a109 = a11 * a32;
  a149 = a149 - a31;
  a200 = a200 * a33;
  a200 = a14 + a200;
  a23 = a23 - a15;
  a33 = a42 * a23;
  a33 = a200 + a33;
  a33 = a153 * a33;
  a83 = a149 * a33;
  a109 = a109 - a83;
  a144 = a144 + a109;
  a109 = a157 * a131;
  a109 = a173 + a109;
  a83 = a159 * a136;
  a109 = a109 + a83;
  a52 = a109 - a52;
  a42 = a42 * a36;
  a128 = a42 * a128;
  a206 = a206 + a128;
  a24 = a24 * a24;
  a157 = a157 * a136;
  a157 = a21 + a157;
  a159 = a159 * a131;
  a157 = a157 - a159;
  a21 = a157 - a21;
  a159 = a24 * a21;
  a206 = a206 + a159;
  a206 = a161 * a206;
  a159 = a52 * a206;
  a31 = a157 - a31;
  a42 = a42 * a37;
  a200 = a200 + a42;
  a173 = a109 - a173;
  a24 = a24 * a173;
  a200 = a200 + a24;
  a200 = a161 * a200;
  a24 = a31 * a200;
  a159 = a159 - a24;
  a144 = a144 + a159;
  a56 = a56 * a140;
  a144 = a144 + a56;
  a141 = a141 - a144;
  a134 = a134 * a30;
  a129 = a129 * a105;
  a134 = a134 - a129;
  a134 = a134 + a65;
  a141 = a141 - a134;
  a142 = a142 * a142;
  a117 = a117 * a117;
  a142 = a142 + a117;
  a145 = a145 * a142;
  a145 = a145 + a143;
  a143 = a149 * a149;
  a142 = a11 * a11;
  a143 = a143 + a142;
  a143 = a153 * a143;
  a145 = a145 + a143;
  a145 = a145 + a18;
  a143 = a31 * a31;
  a142 = a52 * a52;
  a143 = a143 + a142;
  a143 = a161 * a143;
  a145 = a145 + a143;
  a145 = a145 + a59;
  a145 = a145 + a112;
  a112 = a141 / a145;
  a149 = a149 * a151;
  a11 = a11 * a23;
  a149 = a149 + a11;
  a149 = a153 * a149;
  a149 = a149 + a18;
  a157 = a157 - a29;
  a29 = a31 * a157;
  a109 = a109 - a15;
  a15 = a52 * a109;
  a29 = a29 + a15;
  a29 = a161 * a29;
  a149 = a149 + a29;
  a149 = a149 + a59;
  a149 = a149 / a145;
  a32 = a23 * a32;
  a33 = a151 * a33;
  a32 = a32 - a33;
  a33 = a109 * a206;
  a29 = a157 * a200;
  a33 = a33 - a29;
  a32 = a32 + a33;
  a53 = a53 * a154;
  a32 = a32 + a53;
  a35 = a35 - a32;
  a122 = a122 * a30;
  a189 = a189 * a105;
  a122 = a122 - a189;
  a122 = a122 + a65;
  a35 = a35 - a122;
  a122 = a149 * a141;
  a35 = a35 - a122;
  a151 = a151 * a151;
  a23 = a23 * a23;
  a151 = a151 + a23;
  a153 = a153 * a151;
  a153 = a153 + a18;
  a18 = a157 * a157;
  a151 = a109 * a109;
  a18 = a18 + a151;
  a18 = a161 * a18;
  a153 = a153 + a18;
  a153 = a153 + a59;
  a153 = a153 + a150;
  a150 = a149 * a149;
  a150 = a150 * a145;
  a153 = a153 - a150;
  a150 = a35 / a153;
  a157 = a157 * a21;
  a109 = a109 * a173;
  a157 = a157 + a109;
  a157 = a161 * a157;
  a157 = a157 + a59;
  a31 = a31 * a21;
  a52 = a52 * a173;
  a31 = a31 + a52;
  a31 = a161 * a31;
  a31 = a31 + a59;
  a31 = a31 / a145;
  a52 = a31 * a149;
  a52 = a52 * a145;
  a157 = a157 - a52;
  a157 = a157 / a153;
  a206 = a173 * a206;
  a200 = a21 * a200;
  a206 = a206 - a200;
  a146 = a146 * a40;
  a206 = a206 + a146;
  a160 = a160 - a206;
  a22 = a22 * a30;
  a41 = a41 * a105;
  a22 = a22 - a41;
  a22 = a22 + a65;
  a160 = a160 - a22;
  a141 = a31 * a141;
  a35 = a157 * a35;
  a141 = a141 + a35;
  a160 = a160 - a141;
  a21 = a21 * a21;
  a173 = a173 * a173;
  a21 = a21 + a173;
  a161 = a161 * a21;
  a161 = a161 + a59;
  a161 = a161 + a55;
  a55 = a31 * a31;
  a55 = a55 * a145;
  a145 = a157 * a157;
  a145 = a145 * a153;
  a55 = a55 + a145;
  a161 = a161 - a55;
  a160 = a160 / a161;
  a157 = a157 * a160;
  a150 = a150 - a157;
  a149 = a149 * a150;
  a31 = a31 * a160;
  a149 = a149 + a31;
  a112 = a112 - a149;
  a111 = a111 + a112;
  a111 = a2 * a111;
  a60 = a60 + a111;
  res[0][12] = a60;
  a204 = cd_splat(2.0) * a204;
  a46 = a46 + a204;
  a80 = cd_splat(2.0) * a80;
  a46 = a46 + a80;
  a46 = a46 + a150;
  a46 = a2 * a46;
  a63 = a63 + a46;
  res[0][13] = a63;
  a124 = cd_splat(2.0) * a124;
  a34 = a34 + a124;
  a97 = cd_splat(2.0) * a97;
  a34 = a34 + a97;
  a34 = a34 + a160;
  a34 = a2 * a34;
  a64 = a64 + a34;
  res[0][14] = a64;
  a205 = cd_splat(2.0) * a205;
  a115 = a115 + a205;
  a148 = cd_splat(2.0) * a148;
  a115 = a115 + a148;
  a148 = a167 * a68;
  a148 = a87 + a148;
  a205 = a169 * a126;
  a148 = a148 + a205;
  a148 = a148 - a87;
  a205 = a211 * a211;
  a167 = a167 * a126;
  a167 = a66 + a167;
  a169 = a169 * a68;
  a167 = a167 - a169;
  a167 = a167 - a66;
  a169 = a205 * a167;
  a169 = a28 + a169;
  a169 = a170 * a169;
  a169 = a148 * a169;
  a64 = a205 * a148;
  a64 = a14 + a64;
  a64 = a170 * a64;
  a64 = a167 * a64;
  a169 = a169 - a64;
  a64 = a174 * a72;
  a64 = a137 + a64;
  a34 = a176 * a57;
  a64 = a64 + a34;
  a34 = a64 - a87;
  a205 = a205 * a67;
  a126 = a205 * a126;
  a28 = a28 + a126;
  a77 = a77 * a77;
  a174 = a174 * a57;
  a174 = a132 + a174;
  a176 = a176 * a72;
  a174 = a174 - a176;
  a176 = a174 - a132;
  a126 = a77 * a176;
  a126 = a28 + a126;
  a126 = a178 * a126;
  a67 = a34 * a126;
  a174 = a174 - a66;
  a205 = a205 * a68;
  a14 = a14 + a205;
  a64 = a64 - a137;
  a205 = a77 * a64;
  a205 = a14 + a205;
  a205 = a178 * a205;
  a68 = a174 * a205;
  a67 = a67 - a68;
  a169 = a169 + a67;
  a67 = a182 * a138;
  a67 = a139 + a67;
  a68 = a184 * a1;
  a67 = a67 + a68;
  a87 = a67 - a87;
  a77 = a77 * a71;
  a57 = a77 * a57;
  a28 = a28 + a57;
  a113 = a113 * a113;
  a182 = a182 * a1;
  a182 = a49 + a182;
  a184 = a184 * a138;
  a182 = a182 - a184;
  a49 = a182 - a49;
  a184 = a113 * a49;
  a28 = a28 + a184;
  a28 = a186 * a28;
  a184 = a87 * a28;
  a66 = a182 - a66;
  a77 = a77 * a72;
  a14 = a14 + a77;
  a139 = a67 - a139;
  a113 = a113 * a139;
  a14 = a14 + a113;
  a14 = a186 * a14;
  a113 = a66 * a14;
  a184 = a184 - a113;
  a169 = a169 + a184;
  a91 = a91 * a211;
  a169 = a169 + a91;
  a166 = a166 - a169;
  a123 = a123 * a61;
  a96 = a96 * a0;
  a123 = a123 - a96;
  a123 = a123 + a12;
  a166 = a166 - a123;
  a167 = a167 * a167;
  a148 = a148 * a148;
  a167 = a167 + a148;
  a170 = a170 * a167;
  a170 = a170 + a168;
  a168 = a174 * a174;
  a167 = a34 * a34;
  a168 = a168 + a167;
  a168 = a178 * a168;
  a170 = a170 + a168;
  a170 = a170 + a48;
  a168 = a66 * a66;
  a167 = a87 * a87;
  a168 = a168 + a167;
  a168 = a186 * a168;
  a170 = a170 + a168;
  a170 = a170 + a94;
  a170 = a170 + a116;
  a116 = a166 / a170;
  a174 = a174 * a176;
  a34 = a34 * a64;
  a174 = a174 + a34;
  a174 = a178 * a174;
  a174 = a174 + a48;
  a182 = a182 - a132;
  a132 = a66 * a182;
  a67 = a67 - a137;
  a137 = a87 * a67;
  a132 = a132 + a137;
  a132 = a186 * a132;
  a174 = a174 + a132;
  a174 = a174 + a94;
  a174 = a174 / a170;
  a126 = a64 * a126;
  a205 = a176 * a205;
  a126 = a126 - a205;
  a205 = a67 * a28;
  a132 = a182 * a14;
  a205 = a205 - a132;
  a126 = a126 + a205;
  a88 = a88 * a179;
  a126 = a126 + a88;
  a70 = a70 - a126;
  a133 = a133 * a61;
  a73 = a73 * a0;
  a133 = a133 - a73;
  a133 = a133 + a12;
  a70 = a70 - a133;
  a133 = a174 * a166;
  a70 = a70 - a133;
  a176 = a176 * a176;
  a64 = a64 * a64;
  a176 = a176 + a64;
  a178 = a178 * a176;
  a178 = a178 + a48;
  a48 = a182 * a182;
  a176 = a67 * a67;
  a48 = a48 + a176;
  a48 = a186 * a48;
  a178 = a178 + a48;
  a178 = a178 + a94;
  a178 = a178 + a175;
  a175 = a174 * a174;
  a175 = a175 * a170;
  a178 = a178 - a175;
  a175 = a70 / a178;
  a182 = a182 * a49;
  a67 = a67 * a139;
  a182 = a182 + a67;
  a182 = a186 * a182;
  a182 = a182 + a94;
  a66 = a66 * a49;
  a87 = a87 * a139;
  a66 = a66 + a87;
  a66 = a186 * a66;
  a66 = a66 + a94;
  a66 = a66 / a170;
  a87 = a66 * a174;
  a87 = a87 * a170;
  a182 = a182 - a87;
  a182 = a182 / a178;
  a28 = a139 * a28;
  a14 = a49 * a14;
  a28 = a28 - a14;
  a171 = a171 * a75;
  a28 = a28 + a171;
  a185 = a185 - a28;
  a4 = a4 * a61;
  a76 = a76 * a0;
  a4 = a4 - a76;
  a4 = a4 + a12;
  a185 = a185 - a4;
  a166 = a66 * a166;
  a70 = a182 * a70;
  a166 = a166 + a70;
  a185 = a185 - a166;
  a49 = a49 * a49;
  a139 = a139 * a139;
  a49 = a49 + a139;
  a186 = a186 * a49;
  a186 = a186 + a94;
  a186 = a186 + a90;
  a90 = a66 * a66;
  a90 = a90 * a170;
  a170 = a182 * a182;
  a170 = a170 * a178;
  a90 = a90 + a170;
  a186 = a186 - a90;
  a185 = a185 / a186;
  a182 = a182 * a185;
  a175 = a175 - a182;
  a174 = a174 * a175;
  a66 = a66 * a185;
  a174 = a174 + a66;
  a116 = a116 - a174;
  a115 = a115 + a116;
  a115 = a2 * a115;
  a95 = a95 + a115;
  res[0][15] = a95;
  a118 = cd_splat(2.0) * a118;
  a81 = a81 + a118;
  a195 = cd_splat(2.0) * a195;
  a81 = a81 + a195;
  a81 = a81 + a175;
  a81 = a2 * a81;
  a98 = a98 + a81;
  res[0][16] = a98;
  a155 = cd_splat(2.0) * a155;
  a69 = a69 + a155;
  a207 = cd_splat(2.0) * a207;
  a69 = a69 + a207;
  a69 = a69 + a185;
  a2 = a2 * a69;
  a99 = a99 + a2;
  res[0][17] = a99;
}
static void two_arm_weld_FF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23;
  a0 = arg[3][19];
  a1 = arg[3][0];
  a2 = arg[3][2];
  a3 = arg[0][3];
  a4 = cd_vcos(a3);
  a4 = a2 * a4;
  a4 = a1 + a4;
  a5 = arg[3][3];
  a6 = arg[0][4];
  a6 = a3 + a6;
  a7 = cd_vcos(a6);
  a7 = a5 * a7;
  a7 = a4 + a7;
  a8 = arg[3][4];
  a9 = arg[0][5];
  a9 = a6 + a9;
  a10 = cd_vcos(a9);
  a10 = a8 * a10;
  a7 = a7 + a10;
  a11 = arg[0][0];
  a12 = arg[0][2];
  a13 = cd_vcos(a12);
  a14 = arg[3][17];
  a15 = a13 * a14;
  a16 = cd_vsin(a12);
  a17 = arg[3][18];
  a18 = a16 * a17;
  a15 = a15 - a18;
  a18 = a11 + a15;
  a18 = a7 - a18;
  a18 = a0 * a18;
  a19 = arg[3][20];
  a20 = arg[3][1];
  a3 = cd_vsin(a3);
  a2 = a2 * a3;
  a2 = a20 + a2;
  a6 = cd_vsin(a6);
  a5 = a5 * a6;
  a5 = a2 + a5;
  a6 = cd_vsin(a9);
  a8 = a8 * a6;
  a5 = a5 + a8;
  a20 = a5 - a20;
  a6 = arg[0][12];
  a20 = a20 * a6;
  a2 = a5 - a2;
  a3 = arg[0][13];
  a2 = a2 * a3;
  a20 = a20 + a2;
  a2 = arg[0][14];
  a8 = a8 * a2;
  a20 = a20 + a8;
  a8 = arg[0][9];
  a21 = arg[0][11];
  a14 = a16 * a14;
  a17 = a13 * a17;
  a14 = a14 + a17;
  a17 = a21 * a14;
  a17 = a8 - a17;
  a20 = a20 + a17;
  a20 = a19 * a20;
  a18 = a18 - a20;
  res[0][0] = a18;
  a18 = arg[0][1];
  a14 = a18 + a14;
  a5 = a5 - a14;
  a0 = a0 * a5;
  a1 = a7 - a1;
  a1 = a1 * a6;
  a7 = a7 - a4;
  a7 = a7 * a3;
  a1 = a1 + a7;
  a10 = a10 * a2;
  a1 = a1 + a10;
  a10 = arg[0][10];
  a15 = a21 * a15;
  a15 = a10 + a15;
  a1 = a1 - a15;
  a19 = a19 * a1;
  a0 = a0 + a19;
  res[0][1] = a0;
  a0 = arg[3][29];
  a9 = a9 - a12;
  a19 = arg[3][28];
  a9 = a9 - a19;
  a0 = a0 * a9;
  a9 = arg[3][30];
  a6 = a6 + a3;
  a6 = a6 + a2;
  a6 = a6 - a21;
  a9 = a9 * a6;
  a0 = a0 + a9;
  res[0][2] = a0;
  a0 = arg[3][50];
  a9 = arg[3][31];
  a6 = arg[3][33];
  a2 = arg[0][6];
  a3 = cd_vcos(a2);
  a3 = a6 * a3;
  a3 = a9 + a3;
  a19 = arg[3][34];
  a1 = arg[0][7];
  a1 = a2 + a1;
  a15 = cd_vcos(a1);
  a15 = a19 * a15;
  a15 = a3 + a15;
  a7 = arg[3][35];
  a4 = arg[0][8];
  a4 = a1 + a4;
  a5 = cd_vcos(a4);
  a5 = a7 * a5;
  a15 = a15 + a5;
  a14 = arg[3][48];
  a20 = a13 * a14;
  a17 = arg[3][49];
  a22 = a16 * a17;
  a20 = a20 - a22;
  a11 = a11 + a20;
  a11 = a15 - a11;
  a11 = a0 * a11;
  a22 = arg[3][51];
  a23 = arg[3][32];
  a2 = cd_vsin(a2);
  a6 = a6 * a2;
  a6 = a23 + a6;
  a1 = cd_vsin(a1);
  a19 = a19 * a1;
  a19 = a6 + a19;
  a1 = cd_vsin(a4);
  a7 = a7 * a1;
  a19 = a19 + a7;
  a23 = a19 - a23;
  a1 = arg[0][15];
  a23 = a23 * a1;
  a6 = a19 - a6;
  a2 = arg[0][16];
  a6 = a6 * a2;
  a23 = a23 + a6;
  a6 = arg[0][17];
  a7 = a7 * a6;
  a23 = a23 + a7;
  a16 = a16 * a14;
  a13 = a13 * a17;
  a16 = a16 + a13;
  a13 = a21 * a16;
  a8 = a8 - a13;
  a23 = a23 + a8;
  a23 = a22 * a23;
  a11 = a11 - a23;
  res[0][3] = a11;
  a18 = a18 + a16;
  a19 = a19 - a18;
  a0 = a0 * a19;
  a9 = a15 - a9;
  a9 = a9 * a1;
  a15 = a15 - a3;
  a15 = a15 * a2;
  a9 = a9 + a15;
  a5 = a5 * a6;
  a9 = a9 + a5;
  a20 = a21 * a20;
  a10 = a10 + a20;
  a9 = a9 - a10;
  a22 = a22 * a9;
  a0 = a0 + a22;
  res[0][4] = a0;
  a0 = arg[3][60];
  a4 = a4 - a12;
  a12 = arg[3][59];
  a4 = a4 - a12;
  a0 = a0 * a4;
  a4 = arg[3][61];
  a1 = a1 + a2;
  a1 = a1 + a6;
  a1 = a1 - a21;
  a4 = a4 * a1;
  a0 = a0 + a4;
  res[0][5] = a0;
}
static void two_arm_weld_FF_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  a0 = arg[0][3];
  res[0][0] = a0;
  a1 = arg[0][4];
  res[0][1] = a1;
  a2 = arg[0][5];
  res[0][2] = a2;
  a3 = arg[0][6];
  res[0][3] = a3;
  a4 = arg[0][7];
  res[0][4] = a4;
  a5 = arg[0][8];
  res[0][5] = a5;
  a6 = arg[0][0];
  res[0][6] = a6;
  a7 = arg[0][1];
  res[0][7] = a7;
  a8 = arg[0][2];
  res[0][8] = a8;
  a9 = arg[0][12];
  res[0][9] = a9;
  a10 = arg[0][13];
  res[0][10] = a10;
  a11 = arg[0][14];
  res[0][11] = a11;
  a12 = arg[0][15];
  res[0][12] = a12;
  a13 = arg[0][16];
  res[0][13] = a13;
  a14 = arg[0][17];
  res[0][14] = a14;
  a15 = arg[0][9];
  res[0][15] = a15;
  a16 = arg[0][10];
  res[0][16] = a16;
  a17 = arg[0][11];
  res[0][17] = a17;
  a18 = arg[4][19];
  a19 = arg[4][0];
  a20 = arg[4][2];
  a21 = cd_vcos(a0);
  a22 = a20 * a21;
  a22 = a19 + a22;
  a23 = arg[4][3];
  a1 = a0 + a1;
  a24 = cd_vcos(a1);
  a25 = a23 * a24;
  a25 = a22 + a25;
  a26 = arg[4][4];
  a2 = a1 + a2;
  a27 = cd_vcos(a2);
  a28 = a26 * a27;
  a29 = a25 + a28;
  a30 = cd_vcos(a8);
  a31 = arg[4][17];
  a32 = a30 * a31;
  a33 = cd_vsin(a8);
  a34 = arg[4][18];
  a35 = a33 * a34;
  a32 = a32 - a35;
  a35 = a6 + a32;
  a35 = a29 - a35;
  a36 = a18 * a35;
  a37 = arg[4][20];
  a38 = arg[4][1];
  a0 = cd_vsin(a0);
  a20 = a20 * a0;
  a20 = a38 + a20;
  a1 = cd_vsin(a1);
  a23 = a23 * a1;
  a23 = a20 + a23;
  a39 = cd_vsin(a2);
  a26 = a26 * a39;
  a40 = a23 + a26;
  a41 = a40 - a38;
  a41 = a41 * a9;
  a42 = a40 - a20;
  a42 = a42 * a10;
  a41 = a41 + a42;
  a26 = a26 * a11;
  a41 = a41 + a26;
  a31 = a33 * a31;
  a34 = a30 * a34;
  a31 = a31 + a34;
  a34 = a17 * a31;
  a34 = a15 - a34;
  a41 = a41 + a34;
  a41 = a37 * a41;
  a36 = a36 - a41;
  res[0][18] = a36;
  a41 = a7 + a31;
  a41 = a40 - a41;
  a34 = a18 * a41;
  a26 = a29 - a19;
  a26 = a26 * a9;
  a42 = a29 - a22;
  a42 = a42 * a10;
  a26 = a26 + a42;
  a28 = a28 * a11;
  a26 = a26 + a28;
  a28 = a17 * a32;
  a28 = a16 + a28;
  a26 = a26 - a28;
  a37 = a37 * a26;
  a34 = a34 + a37;
  res[0][19] = a34;
  a37 = arg[4][29];
  a2 = a2 - a8;
  a26 = arg[4][28];
  a2 = a2 - a26;
  a26 = a37 * a2;
  a28 = arg[4][30];
  a42 = a9 + a10;
  a43 = a42 + a11;
  a44 = a43 - a17;
  a28 = a28 * a44;
  a26 = a26 + a28;
  res[0][20] = a26;
  a28 = arg[4][50];
  a44 = arg[4][31];
  a45 = arg[4][33];
  a46 = cd_vcos(a3);
  a47 = a45 * a46;
  a47 = a44 + a47;
  a48 = arg[4][34];
  a4 = a3 + a4;
  a49 = cd_vcos(a4);
  a50 = a48 * a49;
  a50 = a47 + a50;
  a51 = arg[4][35];
  a5 = a4 + a5;
  a52 = cd_vcos(a5);
  a53 = a51 * a52;
  a54 = a50 + a53;
  a55 = arg[4][48];
  a56 = a30 * a55;
  a57 = arg[4][49];
  a58 = a33 * a57;
  a56 = a56 - a58;
  a58 = a6 + a56;
  a58 = a54 - a58;
  a59 = a28 * a58;
  a60 = arg[4][51];
  a61 = arg[4][32];
  a3 = cd_vsin(a3);
  a45 = a45 * a3;
  a45 = a61 + a45;
  a4 = cd_vsin(a4);
  a48 = a48 * a4;
  a48 = a45 + a48;
  a62 = cd_vsin(a5);
  a51 = a51 * a62;
  a63 = a48 + a51;
  a64 = a63 - a61;
  a64 = a64 * a12;
  a65 = a63 - a45;
  a65 = a65 * a13;
  a64 = a64 + a65;
  a51 = a51 * a14;
  a64 = a64 + a51;
  a55 = a33 * a55;
  a57 = a30 * a57;
  a55 = a55 + a57;
  a57 = a17 * a55;
  a57 = a15 - a57;
  a64 = a64 + a57;
  a64 = a60 * a64;
  a59 = a59 - a64;
  res[0][21] = a59;
  a64 = a7 + a55;
  a64 = a63 - a64;
  a57 = a28 * a64;
  a51 = a54 - a44;
  a51 = a51 * a12;
  a65 = a54 - a47;
  a65 = a65 * a13;
  a51 = a51 + a65;
  a53 = a53 * a14;
  a51 = a51 + a53;
  a53 = a17 * a56;
  a53 = a16 + a53;
  a51 = a51 - a53;
  a60 = a60 * a51;
  a57 = a57 + a60;
  res[0][22] = a57;
  a60 = arg[4][60];
  a5 = a5 - a8;
  a8 = arg[4][59];
  a5 = a5 - a8;
  a8 = a60 * a5;
  a51 = arg[4][61];
  a53 = a12 + a13;
  a65 = a53 + a14;
  a66 = a65 - a17;
  a51 = a51 * a66;
  a8 = a8 + a51;
  res[0][23] = a8;
  a51 = a56 - a32;
  a66 = a51 * a51;
  a67 = a55 - a31;
  a68 = a67 * a67;
  a66 = a66 + a68;
  a66 = cd_vsqrt(a66);
  a51 = a51 / a66;
  a68 = a51 * a51;
  a67 = a67 / a66;
  a66 = a67 * a67;
  a69 = a68 + a66;
  a69 = a69 + a68;
  a69 = a69 + a66;
  a66 = a51 / a69;
  a68 = a31 * a31;
  a70 = a32 * a32;
  a68 = a68 + a70;
  a70 = a55 * a55;
  a68 = a68 + a70;
  a70 = a56 * a56;
  a68 = a68 + a70;
  a70 = a31 + a55;
  a71 = cd_splat(2.0);
  a70 = a70 / a71;
  a72 = a70 * a70;
  a72 = cd_splat(2.0) * a72;
  a73 = a32 + a56;
  a73 = a73 / a71;
  a71 = a73 * a73;
  a71 = cd_splat(2.0) * a71;
  a72 = a72 + a71;
  a68 = a68 - a72;
  a55 = a55 / a68;
  a70 = a70 / a68;
  a55 = a55 - a70;
  a72 = a55 * a51;
  a31 = a31 / a68;
  a31 = a31 - a70;
  a70 = a31 * a51;
  a73 = a73 / a68;
  a32 = a32 / a68;
  a32 = a73 - a32;
  a71 = a32 * a67;
  a70 = a70 + a71;
  a72 = a72 - a70;
  a56 = a56 / a68;
  a73 = a73 - a56;
  a56 = a73 * a67;
  a72 = a72 + a56;
  a72 = a72 / a69;
  a51 = a72 * a51;
  a56 = a55 - a51;
  a68 = a31 * a31;
  a70 = a32 * a32;
  a68 = a68 + a70;
  a70 = cd_splat(1.0);
  a71 = a68 + a70;
  a74 = a55 * a55;
  a71 = a71 + a74;
  a75 = a73 * a73;
  a71 = a71 + a75;
  a76 = a72 * a72;
  a76 = a76 * a69;
  a71 = a71 - a76;
  a77 = a56 / a71;
  a68 = a68 + a74;
  a68 = a68 + a75;
  a75 = a68 - a76;
  a75 = a75 / a71;
  a56 = a75 * a56;
  a56 = a51 + a56;
  a55 = a55 - a56;
  a68 = a68 + a70;
  a70 = a75 * a75;
  a70 = a70 * a71;
  a76 = a76 + a70;
  a68 = a68 - a76;
  a55 = a55 / a68;
  a76 = a75 * a55;
  a77 = a77 - a76;
  a76 = a72 * a77;
  a70 = a72 * a55;
  a76 = a76 + a70;
  a76 = a66 - a76;
  a76 = a76 * a59;
  a70 = a31 + a51;
  a56 = a70 / a71;
  a70 = a75 * a70;
  a70 = a70 - a51;
  a31 = a31 - a70;
  a31 = a31 / a68;
  a70 = a75 * a31;
  a56 = a56 - a70;
  a70 = a72 * a56;
  a51 = a72 * a31;
  a70 = a70 + a51;
  a66 = a66 + a70;
  a66 = a66 * a36;
  a69 = a67 / a69;
  a67 = a72 * a67;
  a70 = a32 + a67;
  a51 = a70 / a71;
  a70 = a75 * a70;
  a70 = a70 - a67;
  a32 = a32 - a70;
  a32 = a32 / a68;
  a70 = a75 * a32;
  a51 = a51 - a70;
  a70 = a72 * a51;
  a74 = a72 * a32;
  a70 = a70 + a74;
  a70 = a69 + a70;
  a70 = a70 * a34;
  a66 = a66 + a70;
  a70 = cd_splat(1.0) / a71;
  a74 = a75 / a68;
  a78 = a75 * a74;
  a70 = a70 + a78;
  a78 = a72 * a70;
  a79 = a72 * a74;
  a78 = a78 - a79;
  a78 = a78 * a26;
  a66 = a66 + a78;
  a76 = a76 - a66;
  a66 = a73 - a67;
  a71 = a66 / a71;
  a66 = a75 * a66;
  a67 = a67 + a66;
  a73 = a73 - a67;
  a73 = a73 / a68;
  a75 = a75 * a73;
  a71 = a71 - a75;
  a75 = a72 * a71;
  a67 = a72 * a73;
  a75 = a75 + a67;
  a69 = a69 - a75;
  a69 = a69 * a57;
  a76 = a76 + a69;
  a72 = a72 / a68;
  a72 = a72 - a79;
  a72 = a72 * a8;
  a76 = a76 - a72;
  res[0][24] = a76;
  a56 = a56 * a36;
  a51 = a51 * a34;
  a56 = a56 + a51;
  a70 = a70 * a26;
  a56 = a56 + a70;
  a77 = a77 * a59;
  a56 = a56 + a77;
  a71 = a71 * a57;
  a56 = a56 + a71;
  a71 = a74 * a8;
  a56 = a56 - a71;
  res[0][25] = a56;
  a31 = a31 * a36;
  a32 = a32 * a34;
  a31 = a31 + a32;
  a74 = a74 * a26;
  a31 = a31 - a74;
  a55 = a55 * a59;
  a31 = a31 + a55;
  a73 = a73 * a57;
  a31 = a31 + a73;
  a8 = a8 / a68;
  a31 = a31 + a8;
  res[0][26] = a31;
  a31 = cd_splat(0.5);
  a8 = arg[4][62];
  a68 = a31 * a8;
  a73 = a15 * a15;
  a57 = a16 * a16;
  a73 = a73 + a57;
  a68 = a68 * a73;
  a73 = arg[4][63];
  a73 = a31 * a73;
  a57 = a17 * a17;
  a73 = a73 * a57;
  a68 = a68 + a73;
  a73 = arg[4][64];
  a57 = a73 * a6;
  a55 = arg[4][65];
  a59 = a55 * a7;
  a57 = a57 + a59;
  a8 = a8 * a57;
  a68 = a68 - a8;
  a8 = arg[4][5];
  a57 = arg[4][11];
  a59 = a57 * a0;
  a59 = a38 + a59;
  a74 = arg[4][12];
  a26 = a74 * a21;
  a59 = a59 + a26;
  a26 = a59 - a38;
  a26 = a9 * a26;
  a26 = a26 * a26;
  a57 = a57 * a21;
  a57 = a19 + a57;
  a74 = a74 * a0;
  a57 = a57 - a74;
  a74 = a57 - a19;
  a74 = a9 * a74;
  a74 = a74 * a74;
  a26 = a26 + a74;
  a26 = a8 * a26;
  a74 = arg[4][8];
  a74 = a74 * a9;
  a74 = a74 * a9;
  a26 = a26 + a74;
  a74 = arg[4][6];
  a0 = arg[4][13];
  a21 = a0 * a1;
  a21 = a20 + a21;
  a32 = arg[4][14];
  a34 = a32 * a24;
  a21 = a21 + a34;
  a34 = a21 - a38;
  a34 = a9 * a34;
  a36 = a21 - a20;
  a36 = a10 * a36;
  a34 = a34 + a36;
  a34 = a34 * a34;
  a0 = a0 * a24;
  a0 = a22 + a0;
  a32 = a32 * a1;
  a0 = a0 - a32;
  a32 = a0 - a19;
  a32 = a9 * a32;
  a1 = a0 - a22;
  a1 = a10 * a1;
  a32 = a32 + a1;
  a32 = a32 * a32;
  a34 = a34 + a32;
  a34 = a74 * a34;
  a32 = arg[4][9];
  a32 = a32 * a42;
  a32 = a32 * a42;
  a34 = a34 + a32;
  a26 = a26 + a34;
  a34 = arg[4][7];
  a32 = arg[4][15];
  a42 = a32 * a39;
  a42 = a23 + a42;
  a1 = arg[4][16];
  a24 = a1 * a27;
  a42 = a42 + a24;
  a38 = a42 - a38;
  a38 = a9 * a38;
  a20 = a42 - a20;
  a20 = a10 * a20;
  a38 = a38 + a20;
  a23 = a42 - a23;
  a23 = a11 * a23;
  a38 = a38 + a23;
  a38 = a38 * a38;
  a32 = a32 * a27;
  a32 = a25 + a32;
  a1 = a1 * a39;
  a32 = a32 - a1;
  a19 = a32 - a19;
  a19 = a9 * a19;
  a22 = a32 - a22;
  a22 = a10 * a22;
  a19 = a19 + a22;
  a25 = a32 - a25;
  a25 = a11 * a25;
  a19 = a19 + a25;
  a19 = a19 * a19;
  a38 = a38 + a19;
  a38 = a34 * a38;
  a19 = arg[4][10];
  a19 = a19 * a43;
  a19 = a19 * a43;
  a38 = a38 + a19;
  a26 = a26 + a38;
  a26 = a31 * a26;
  a38 = arg[4][25];
  a9 = a9 * a9;
  a38 = a38 * a9;
  a9 = arg[4][26];
  a10 = a10 * a10;
  a9 = a9 * a10;
  a38 = a38 + a9;
  a9 = arg[4][27];
  a11 = a11 * a11;
  a9 = a9 * a11;
  a38 = a38 + a9;
  a38 = a31 * a38;
  a26 = a26 + a38;
  a68 = a68 + a26;
  a57 = a73 * a57;
  a59 = a55 * a59;
  a57 = a57 + a59;
  a8 = a8 * a57;
  a0 = a73 * a0;
  a21 = a55 * a21;
  a0 = a0 + a21;
  a74 = a74 * a0;
  a8 = a8 + a74;
  a32 = a73 * a32;
  a42 = a55 * a42;
  a32 = a32 + a42;
  a34 = a34 * a32;
  a8 = a8 + a34;
  a68 = a68 - a8;
  a18 = a31 * a18;
  a35 = a35 * a35;
  a41 = a41 * a41;
  a35 = a35 + a41;
  a18 = a18 * a35;
  a68 = a68 + a18;
  a37 = a31 * a37;
  a37 = a37 * a2;
  a37 = a37 * a2;
  a68 = a68 + a37;
  a37 = arg[4][36];
  a2 = arg[4][42];
  a18 = a2 * a3;
  a18 = a61 + a18;
  a35 = arg[4][43];
  a41 = a35 * a46;
  a18 = a18 + a41;
  a41 = a18 - a61;
  a41 = a12 * a41;
  a41 = a41 * a41;
  a2 = a2 * a46;
  a2 = a44 + a2;
  a35 = a35 * a3;
  a2 = a2 - a35;
  a35 = a2 - a44;
  a35 = a12 * a35;
  a35 = a35 * a35;
  a41 = a41 + a35;
  a41 = a37 * a41;
  a35 = arg[4][39];
  a35 = a35 * a12;
  a35 = a35 * a12;
  a41 = a41 + a35;
  a35 = arg[4][37];
  a3 = arg[4][44];
  a46 = a3 * a4;
  a46 = a45 + a46;
  a8 = arg[4][45];
  a34 = a8 * a49;
  a46 = a46 + a34;
  a34 = a46 - a61;
  a34 = a12 * a34;
  a32 = a46 - a45;
  a32 = a13 * a32;
  a34 = a34 + a32;
  a34 = a34 * a34;
  a3 = a3 * a49;
  a3 = a47 + a3;
  a8 = a8 * a4;
  a3 = a3 - a8;
  a8 = a3 - a44;
  a8 = a12 * a8;
  a4 = a3 - a47;
  a4 = a13 * a4;
  a8 = a8 + a4;
  a8 = a8 * a8;
  a34 = a34 + a8;
  a34 = a35 * a34;
  a8 = arg[4][40];
  a8 = a8 * a53;
  a8 = a8 * a53;
  a34 = a34 + a8;
  a41 = a41 + a34;
  a34 = arg[4][38];
  a8 = arg[4][46];
  a53 = a8 * a62;
  a53 = a48 + a53;
  a4 = arg[4][47];
  a49 = a4 * a52;
  a53 = a53 + a49;
  a61 = a53 - a61;
  a61 = a12 * a61;
  a45 = a53 - a45;
  a45 = a13 * a45;
  a61 = a61 + a45;
  a48 = a53 - a48;
  a48 = a14 * a48;
  a61 = a61 + a48;
  a61 = a61 * a61;
  a8 = a8 * a52;
  a8 = a50 + a8;
  a4 = a4 * a62;
  a8 = a8 - a4;
  a44 = a8 - a44;
  a44 = a12 * a44;
  a47 = a8 - a47;
  a47 = a13 * a47;
  a44 = a44 + a47;
  a50 = a8 - a50;
  a50 = a14 * a50;
  a44 = a44 + a50;
  a44 = a44 * a44;
  a61 = a61 + a44;
  a61 = a34 * a61;
  a44 = arg[4][41];
  a44 = a44 * a65;
  a44 = a44 * a65;
  a61 = a61 + a44;
  a41 = a41 + a61;
  a41 = a31 * a41;
  a61 = arg[4][56];
  a12 = a12 * a12;
  a61 = a61 * a12;
  a12 = arg[4][57];
  a13 = a13 * a13;
  a12 = a12 * a13;
  a61 = a61 + a12;
  a12 = arg[4][58];
  a14 = a14 * a14;
  a12 = a12 * a14;
  a61 = a61 + a12;
  a61 = a31 * a61;
  a41 = a41 + a61;
  a68 = a68 + a41;
  a2 = a73 * a2;
  a18 = a55 * a18;
  a2 = a2 + a18;
  a37 = a37 * a2;
  a3 = a73 * a3;
  a46 = a55 * a46;
  a3 = a3 + a46;
  a35 = a35 * a3;
  a37 = a37 + a35;
  a73 = a73 * a8;
  a55 = a55 * a53;
  a73 = a73 + a55;
  a34 = a34 * a73;
  a37 = a37 + a34;
  a68 = a68 - a37;
  a28 = a31 * a28;
  a58 = a58 * a58;
  a64 = a64 * a64;
  a58 = a58 + a64;
  a28 = a28 * a58;
  a68 = a68 + a28;
  a31 = a31 * a60;
  a31 = a31 * a5;
  a31 = a31 * a5;
  a68 = a68 + a31;
  res[0][27] = a68;
  a68 = cd_splat(0.0);
  res[0][28] = a68;
  res[0][29] = a29;
  res[0][30] = a40;
  res[0][31] = a54;
  res[0][32] = a63;
  a63 = arg[5][0];
  a54 = arg[5][4];
  a40 = a30 * a54;
  a29 = arg[5][5];
  a31 = a33 * a29;
  a40 = a40 - a31;
  a6 = a6 + a40;
  a31 = arg[5][2];
  a31 = a6 - a31;
  a31 = a63 * a31;
  a5 = arg[5][1];
  a33 = a33 * a54;
  a30 = a30 * a29;
  a33 = a33 + a30;
  a7 = a7 + a33;
  a30 = arg[5][3];
  a30 = a7 - a30;
  a30 = a5 * a30;
  a31 = a31 + a30;
  a30 = -a31;
  a29 = cd_b2d(a68 < a30);
  a54 = arg[5][6];
  a54 = a54 * a31;
  a31 = arg[5][7];
  a33 = a17 * a33;
  a15 = a15 - a33;
  a15 = a63 * a15;
  a17 = a17 * a40;
  a16 = a16 + a17;
  a16 = a5 * a16;
  a15 = a15 + a16;
  a31 = a31 * a15;
  a54 = a54 + a31;
  a54 = -a54;
  a68 = cd_vfmax(a68, a54);
  a63 = a68 * a63;
  a63 = cd_vif0(a29, a63);
  res[0][33] = a63;
  a68 = a68 * a5;
  a29 = cd_vif0(a29, a68);
  res[0][34] = a29;
  res[0][35] = a6;
  res[0][36] = a7;
  res[0][37] = a30;
}
/* Lane kernels of two_arm_weld_control_batch.c (linked into the same library). */
void two_arm_weld_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_weld_wall_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_weld_FF, scalar and batch (template derive/templates/run_common.c).
 * ------------------------------------------------------------------------------------------- */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef CD_LAW_DEFINED
#define CD_LAW_DEFINED
/* A control law as the loops see it (coopdyn.laws binds it from the law's own library and its
 * manifest entry): its kernel f (scalar; derive/law.py LAW_INPUTS -> LAW_OUTPUTS) and f_v (the
 * same over SIMD lanes, used by batch libraries only), its numbers of states, signals and
 * parameters, the kernel's work sizes and the anti-windup flag of each state (held while a joint
 * saturates). */
typedef int (*cd_law_fn)(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem);
typedef struct {
  cd_law_fn f;
  void* f_v;
  long long nx, nsig, nlp, sz_arg, sz_res, sz_iw, sz_w;
  const long long* anti_windup;
} cd_law_t;
/* Forward sensitivities (coopdyn.sensitivity; derive/sensitivity.py writes the functions): NULL
 * in a plain run. The scalar loop calls sample(ctx, in) at every control sample after the law and
 * the saturation, in = (y, the law's states and the torques before the sample, p, lp, wp, sched,
 * task, w, q0, qref, tau_max, t, dt_c, measuring, the saturation flags, hold (1.0: the anti-windup
 * states were held), the applied torques), and step(ctx, in, y_next) for every RK4 step instead of
 * its own cstep, in = (y, tau, w, p, wp, dt): the step's tangent comes with the next state (the
 * same operations as cstep, so a sensitivity run's trajectory is the plain run's). */
typedef struct {
  void* ctx;
  int (*sample)(void* ctx, const casadi_real* const* in);
  int (*step)(void* ctx, const casadi_real* const* in, casadi_real* y_next);
} cd_sens_t;
#ifdef CD_VECTOR
typedef void (*cd_law_v_fn)(const cdv* const* arg, cdv* const* res);
/* Forward sensitivities of a batch (coopdyn.sensitivity_batch): NULL in a plain batch. The batch
 * loop calls sample(ctx, m0, active, in) at every control sample of the block of members m0 ..
 * m0 + CD_LANES - 1 after the law and the saturation, active[l] = lane l still runs, in = the
 * scalar loop's cd_sens_t sample inputs over lanes (tau_max, the saturation flags and hold per
 * lane too), and step(ctx, m0, in, y_next) for every RK4 step instead of its own cstep_v. */
typedef struct {
  void* ctx;
  int (*sample)(void* ctx, long long m0, const int* active, const cdv* const* in);
  int (*step)(void* ctx, long long m0, const cdv* const* in, cdv* y_next);
} cd_sens_v_t;
#endif
#endif
#define two_arm_weld_FF_NA 2
#define two_arm_weld_FF_NQ 9
#define two_arm_weld_FF_NZ 9
#define two_arm_weld_FF_NY (2 * 9)
#define two_arm_weld_FF_NL 3
#define two_arm_weld_FF_NP 66

/* Record offsets (two_arm_weld_FF_R_<signal>) and metric indices (two_arm_weld_FF_M_<metric>), generated from the
 * one declaration in coopdyn.signals. */
#define two_arm_weld_FF_R_q 0
#define two_arm_weld_FF_R_qd 9
#define two_arm_weld_FF_R_f_grasp 18
#define two_arm_weld_FF_R_internal 24
#define two_arm_weld_FF_R_energy 27
#define two_arm_weld_FF_R_constraint_residual 28
#define two_arm_weld_FF_R_ee_pos 29
#define two_arm_weld_FF_R_f_contact 33
#define two_arm_weld_FF_R_contact_point 35
#define two_arm_weld_FF_R_penetration 37
#define two_arm_weld_FF_R_pose_des 38
#define two_arm_weld_FF_R_vel_des 41
#define two_arm_weld_FF_R_acc_des 44
#define two_arm_weld_FF_R_ee_pos_des 47
#define two_arm_weld_FF_R_internal_des 51
#define two_arm_weld_FF_R_tau_cmd 54
#define two_arm_weld_FF_R_tau 60
#define two_arm_weld_FF_R_saturated 66
#define two_arm_weld_FF_R_END 72
#define two_arm_weld_FF_M_pos_err_max 0
#define two_arm_weld_FF_M_pos_err_rms 1
#define two_arm_weld_FF_M_phi_err_max 2
#define two_arm_weld_FF_M_y_err_steady 3
#define two_arm_weld_FF_M_phi_err_steady 4
#define two_arm_weld_FF_M_ee_err_max 5
#define two_arm_weld_FF_M_ee_err_rms 6
#define two_arm_weld_FF_M_contact_force_peak 7
#define two_arm_weld_FF_M_contact_force_steady 8
#define two_arm_weld_FF_M_contact_start 9
#define two_arm_weld_FF_M_internal_err_max 10
#define two_arm_weld_FF_M_internal_err_rms 11
#define two_arm_weld_FF_M_internal_err_peak_time 12
#define two_arm_weld_FF_M_internal_err_max_post_impact 13
#define two_arm_weld_FF_M_err_max_inflection 14
#define two_arm_weld_FF_M_grasp_force_peak 15
#define two_arm_weld_FF_M_torque_peak 16
#define two_arm_weld_FF_M_saturation_time_max 17
#define two_arm_weld_FF_M_constraint_residual_max 18
#define two_arm_weld_FF_M_vel_err_steady_max 19
#define two_arm_weld_FF_M_omega_err_steady_max 20
#define two_arm_weld_FF_M_energy_max 21
#define two_arm_weld_FF_M_energy_final 22
#define two_arm_weld_FF_M_phi_err_rms 23
#define two_arm_weld_FF_M_pose_err_sq 24
#define two_arm_weld_FF_M_ee_err_sq 25
#define two_arm_weld_FF_M_internal_err_sq 26
#define two_arm_weld_FF_M_torque_sq 27
#define two_arm_weld_FF_M_contact_force_sq 28
#define two_arm_weld_FF_M_END 29

static const int two_arm_weld_FF_rigid[2] = {0, 0};
/* ---------------------------------------------------------------------------------------------
 * coopdyn desired trajectory through knots (template derive/templates/task_eval.c; included
 * textually into generated C files). Plain C99, no globals, no libm.
 *
 * data = [1.0, K, knot_0, ..., knot_{K-1}], each knot 10 doubles
 *        t, x, y, phi, vx, vy, omega, ax, ay, alpha   (s; m, m, rad; per s; per s^2)
 * Knot times strictly increasing. Between knots a and b (h = t_b - t_a, tau = t - t_a), per
 * coordinate, the quintic Hermite segment matching position, rate and acceleration at both ends:
 *   p = p0 + v0 tau + a0/2 tau^2 + b3 tau^3 + b4 tau^4 + b5 tau^5,  d = p1 - p0,
 *   b3 h^3 = 10 d - (6 v0 + 4 v1) h - (1.5 a0 - 0.5 a1) h^2
 *   b4 h^4 = -15 d + (8 v0 + 7 v1) h + (1.5 a0 - a1) h^2
 *   b5 h^5 = 6 d - (3 v0 + 3 v1) h - (0.5 a0 - 0.5 a1) h^2
 * A time exactly at a knot starts the next segment (tau = 0: the knot's values exactly).
 * t < t_0: the first pose, zero rates and accelerations; t >= t_{K-1}: the last pose, zero rates.
 * The operations are those of coopdyn.tasks (NumPy), in the same order.
 * Reads data[0 .. 1 + 10 K] only; K < 2 (or not a count) gives NaN outputs without reading knots.
 * ------------------------------------------------------------------------------------------- */
#ifndef CD_TASK_EVAL_C
#define CD_TASK_EVAL_C

#define CD_KNOT_WIDTH 10

static void cd_knots_hold(const double* knot, double* pose, double* vel, double* acc)
{
    int j;
    for (j = 0; j < 3; ++j) {
        pose[j] = knot[1 + j];
        vel[j] = 0.0;
        acc[j] = 0.0;
    }
}

static void cd_knots_eval(double t, const double* data, double* pose, double* vel, double* acc)
{
    const double kd = data[1];
    const double* kn = data + 2;
    const double* k0;
    const double* k1;
    long long K, lo, hi, mid;
    double h, hh, h2, h3, tau;
    int j;
    if (!(kd >= 2.0 && kd <= 1.0e15)) { /* also NaN */
        for (j = 0; j < 3; ++j) {
            pose[j] = vel[j] = acc[j] = 0.0 / 0.0;
        }
        return;
    }
    K = (long long)kd;
    if (t < kn[0]) {
        cd_knots_hold(kn, pose, vel, acc);
        return;
    }
    if (t >= kn[(K - 1) * CD_KNOT_WIDTH]) {
        cd_knots_hold(kn + (K - 1) * CD_KNOT_WIDTH, pose, vel, acc);
        return;
    }
    /* invariant t_lo <= t < t_hi (a NaN t ends in segment 0 and gives NaN) */
    lo = 0;
    hi = K - 1;
    while (hi - lo > 1) {
        mid = lo + (hi - lo) / 2;
        if (t >= kn[mid * CD_KNOT_WIDTH])
            lo = mid;
        else
            hi = mid;
    }
    k0 = kn + lo * CD_KNOT_WIDTH;
    k1 = k0 + CD_KNOT_WIDTH;
    hh = k1[0] - k0[0];
    h2 = hh * hh;
    h3 = h2 * hh;
    h = hh;
    tau = t - k0[0];
    for (j = 0; j < 3; ++j) {
        const double p0 = k0[1 + j], v0 = k0[4 + j], a0 = k0[7 + j];
        const double p1 = k1[1 + j], v1 = k1[4 + j], a1 = k1[7 + j];
        const double d = p1 - p0;
        const double c3 = 10.0 * d - (6.0 * v0 + 4.0 * v1) * h - (1.5 * a0 - 0.5 * a1) * h2;
        const double c4 = -15.0 * d + (8.0 * v0 + 7.0 * v1) * h + (1.5 * a0 - a1) * h2;
        const double c5 = 6.0 * d - (3.0 * v0 + 3.0 * v1) * h - (0.5 * a0 - 0.5 * a1) * h2;
        const double b3 = c3 / h3, b4 = c4 / (h3 * h), b5 = c5 / (h3 * h2);
        pose[j] = p0 + tau * (v0 + tau * (0.5 * a0 + tau * (b3 + tau * (b4 + tau * b5))));
        vel[j] = v0 + tau * (a0 + tau * (3.0 * b3 + tau * (4.0 * b4 + tau * (5.0 * b5))));
        acc[j] = a0 + tau * (6.0 * b3 + tau * (12.0 * b4 + tau * (20.0 * b5)));
    }
}

#endif /* CD_TASK_EVAL_C */

static const int two_arm_weld_FF_arm_of[6] = {0, 0, 0, 1, 1, 1};     /* arm of each joint */
static const int two_arm_weld_FF_wrench_of[2] = {0, 3};  /* offset of each arm's grasp wrench */

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long two_arm_weld_FF_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 2; ++i) {
    if (two_arm_weld_FF_rigid[i]) {
      if (s2[i] != s2[i]) { *bad = i; return 3; }
      if (fabs(s2[i]) < sing_tol) { *bad = i; return 2; }
    }
  }
  for (i = 0; i < 9; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i])) return 1;
  return 0;
}

/* A step that turned NaN: an RK4 stage left the workspace or met a singularity inside the step.
 * Blame the rigid arm nearest its elbow singularity if it is near one (|s2| < 0.05): status 2;
 * else status 1. */
static long long two_arm_weld_FF_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 2; ++i)
    if (two_arm_weld_FF_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
  return status;
}

/* Summary metrics (manifest "metric_names", definitions: coopdyn.signals) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s, rho^2 of the
 * pose cost [m^2], the control period [s] (the weight of a control sample in the integral costs). */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real j_pose, j_ee, j_int, j_tau, j_fc;  /* integral costs */
  casadi_real tau_arm[2];
  long long n, late, after, ieq_n, infl_n;
} two_arm_weld_FF_acc;

static void two_arm_weld_FF_acc_init(two_arm_weld_FF_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void two_arm_weld_FF_acc_row(two_arm_weld_FF_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 2, NQ = 9, NL = 3, NJ = 6, NF = 6, NC = 1 };  /* NC contact pairs */
  const casadi_real *mq = row0 + two_arm_weld_FF_R_q, *mqd = row0 + two_arm_weld_FF_R_qd, *mf = row0 + two_arm_weld_FF_R_f_grasp;
  const casadi_real *mt = row0 + two_arm_weld_FF_R_internal, *mres = row0 + two_arm_weld_FF_R_constraint_residual;
  const casadi_real *mee = row0 + two_arm_weld_FF_R_ee_pos, *mfc = row0 + two_arm_weld_FF_R_f_contact, *mpen = row0 + two_arm_weld_FF_R_penetration;
  const casadi_real *pose_des = row0 + two_arm_weld_FF_R_pose_des, *vel_des = row0 + two_arm_weld_FF_R_vel_des;
  const casadi_real *ee_des = row0 + two_arm_weld_FF_R_ee_pos_des, *t_des = row0 + two_arm_weld_FF_R_internal_des;
  const casadi_real *tau = row0 + two_arm_weld_FF_R_tau, energy = row0[two_arm_weld_FF_R_energy];
  casadi_real ex = pose_des[0] - mq[NQ - 3], ey = pose_des[1] - mq[NQ - 2], ephi = pose_des[2] - mq[NQ - 1];
  casadi_real fcx = mfc[0], fcy = mfc[1], pen = mpen[0], pe = sqrt(ex * ex + ey * ey), fc;
  int late = t >= mpar[2] - mpar[1], after = t >= mpar[0], i, j;
  for (i = 1; i < NC; ++i) {  /* the resultant contact force, the deepest penetration */
    fcx += mfc[2 * i]; fcy += mfc[2 * i + 1];
    if (mpen[i] > pen) pen = mpen[i];
  }
  fc = sqrt(fcx * fcx + fcy * fcy);
  if (t < mpar[2]) {  /* integral costs: a control sample before the end, weight = the control period */
    casadi_real wq = mpar[5], s_ee = 0, s_int = 0, s_tau = 0;
    for (i = 0; i < NA; ++i) {
      casadi_real dx = ee_des[2 * i] - mee[2 * i], dy = ee_des[2 * i + 1] - mee[2 * i + 1];
      s_ee += dx * dx + dy * dy;
    }
    for (j = 0; j < NL; ++j) s_int += (mt[j] - t_des[j]) * (mt[j] - t_des[j]);
    for (j = 0; j < NJ; ++j) s_tau += tau[j] * tau[j];
    a->j_pose += wq * (ex * ex + ey * ey + mpar[4] * ephi * ephi);
    a->j_ee += wq * s_ee; a->j_int += wq * s_int; a->j_tau += wq * s_tau; a->j_fc += wq * fc * fc;
  }
  ++a->n;
  if (pe > a->pe_max) a->pe_max = pe;
  a->pe_sq += pe * pe;
  if (fabs(ephi) > a->phi_max) a->phi_max = fabs(ephi);
  a->phi_sq += ephi * ephi;
  if (fc > a->fc_max) a->fc_max = fc;
  if (late) {
    casadi_real dvx = vel_des[0] - mqd[NQ - 3], dvy = vel_des[1] - mqd[NQ - 2], dv = sqrt(dvx * dvx + dvy * dvy);
    casadi_real dw = fabs(vel_des[2] - mqd[NQ - 1]);
    ++a->late; a->y_late += ey; a->phi_late += ephi; a->fc_late += fc;
    if (dv > a->v_late) a->v_late = dv;
    if (dw > a->w_late) a->w_late = dw;
  }
  if (energy > a->e_max) a->e_max = energy;
  a->e_last = energy;
  for (i = 0; i < NA; ++i) {
    casadi_real dx = ee_des[2 * i] - mee[2 * i], dy = ee_des[2 * i + 1] - mee[2 * i + 1];
    const casadi_real* fi = mf + two_arm_weld_FF_wrench_of[i];
    casadi_real e = sqrt(dx * dx + dy * dy), g = sqrt(fi[0] * fi[0] + fi[1] * fi[1]);
    if (e > a->ee_max) a->ee_max = e;
    a->ee_sq += e * e;
    if (g > a->fg_max) a->fg_max = g;
  }
  if (pen > 0 && a->t_on != a->t_on) a->t_on = t;
  if (after) {
    casadi_real ie = 0;
    int quiet = !(a->t_on == a->t_on && t >= a->t_on && t < a->t_on + 0.1);
    ++a->after;
    for (j = 0; j < NL; ++j) {
      casadi_real e = fabs(mt[j] - t_des[j]);
      if (e > ie) ie = e;
      a->ie_sq += e * e;
    }
    if (ie > a->ie_max) { a->ie_max = ie; a->ie_t = t; }  /* the first time of the largest error */
    if (quiet) { ++a->ieq_n; if (ie > a->ieq_max) a->ieq_max = ie; }
  }
  if (fabs(t - (mpar[3])) <= 2.0) { ++a->infl_n; if (pe > a->infl) a->infl = pe; }
  for (i = 0; i < NJ; ++i) {
    if (fabs(tau[i]) > a->tau_max) a->tau_max = fabs(tau[i]);
    if (fabs(tau[i]) > a->tau_arm[two_arm_weld_FF_arm_of[i]]) a->tau_arm[two_arm_weld_FF_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_weld_FF_acc_finish(const two_arm_weld_FF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 3, NJ = 6 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
#define M_(name) metrics[two_arm_weld_FF_M_##name]
  M_(pos_err_max) = a->pe_max; M_(pos_err_rms) = a->n ? sqrt(a->pe_sq / a->n) : NAN; M_(phi_err_max) = deg * a->phi_max;
  M_(y_err_steady) = a->late ? a->y_late / a->late : NAN; M_(phi_err_steady) = a->late ? deg * a->phi_late / a->late : NAN;
  M_(ee_err_max) = a->ee_max; M_(ee_err_rms) = a->n ? sqrt(a->ee_sq / (a->n * NA)) : NAN;
  M_(contact_force_peak) = a->fc_max; M_(contact_force_steady) = a->late ? a->fc_late / a->late : NAN;
  M_(contact_start) = a->t_on;
  M_(internal_err_max) = a->after ? a->ie_max : 0.0; M_(internal_err_rms) = a->after ? sqrt(a->ie_sq / (a->after * NL)) : 0.0;
  M_(internal_err_peak_time) = a->ie_t; M_(internal_err_max_post_impact) = a->ieq_max;
  M_(err_max_inflection) = a->infl_n ? a->infl : NAN; M_(grasp_force_peak) = a->fg_max;
  M_(torque_peak) = a->tau_max; M_(saturation_time_max) = st; M_(constraint_residual_max) = a->res_max;
  M_(vel_err_steady_max) = a->late ? a->v_late : NAN; M_(omega_err_steady_max) = a->late ? deg * a->w_late : NAN;
  M_(energy_max) = a->n ? a->e_max : NAN; M_(energy_final) = a->e_last; M_(phi_err_rms) = a->n ? deg * sqrt(a->phi_sq / a->n) : NAN;
  M_(pose_err_sq) = a->j_pose; M_(ee_err_sq) = a->j_ee; M_(internal_err_sq) = a->j_int;
  M_(torque_sq) = a->j_tau; M_(contact_force_sq) = a->j_fc;
#undef M_
  /* then per arm (coopdyn.signals.PER_ARM): peak torque, longest saturation */
  for (i = 0; i < NA; ++i) metrics[two_arm_weld_FF_M_END + i] = a->tau_arm[i], metrics[two_arm_weld_FF_M_END + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[two_arm_weld_FF_M_END + NA + two_arm_weld_FF_arm_of[i]]) metrics[two_arm_weld_FF_M_END + NA + two_arm_weld_FF_arm_of[i]] = sat_time[i];
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_weld_FF with a control law (template derive/templates/batch_loop.c):
 * law->f_v is the law's lane kernel (its own library, compiled with the same lane count).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_weld_FF_law_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (NJ), p (NP), lp (law->nlp), sched (NSCH), task_data (ntask, all members
 * of one kind: runtime/tasks.py),
 * wp (NWP), w_ext (3), tau_max (NJ), measure (1), mpar (6); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_weld_FF_law_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (NJ), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * sens: the sensitivities' hooks (cd_sens_v_t, run_common.c), NULL in a plain batch.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_weld_FF_law_batch(
    const cd_law_t* law, long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* lp, const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics, const cd_sens_v_t* sens)
{
  enum { W = CD_LANES, NA = 2, NJ = 6, NF = 6, NQ = 9, NY = 2 * 9, NL = 3, NBASE = 72, NPLANT = 38,
         NP = 66, NSCH = 8, NPP = 7, NWP = 8, NMET = 33 };
  const int s_curve = ntask == NPP + 1;  /* else knots: each lane evaluates its own */
  const long long NX = law->nx, NSIG = law->nsig, NLP = law->nlp, NREC = NBASE + law->nsig;
  const long long* anti_windup = law->anti_windup;
  cd_law_v_fn law_v = (cd_law_v_fn)law->f_v;
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ], tau_cmd[NJ];
    cdv wall_f[2 * 1], wall_w[3], wall_p[2 * 1], wall_d[1], f_meas[NF];
    cdv xs[NX > 0 ? NX : 1], xs_next[NX > 0 ? NX : 1], sig[NSIG > 0 ? NSIG : 1], t_des[NL > 0 ? NL : 1], task[9], Q0[NJ], meas;
    cdv ee_des[2 * NA], task_des[9], row[NPLANT];
    cdv P[NP], LP[NLP > 0 ? NLP : 1], SCH[NSCH], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt), tcv = cd_splat(dt * (casadi_real)n_sub);
    casadi_real sat[NJ][W], rowbuf[NREC];
    cdv xs_prev[NX > 0 ? NX : 1], u_prev[NJ], SAT[NJ], TMAX[NJ], HOLD;  /* for the sensitivities */
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, rec_now, met_now;
    long long i;
    two_arm_weld_FF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_weld_FF_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < NJ; ++i) {
        qref[i][l] = qref0[m * NJ + i]; Q0[i][l] = qref0[m * NJ + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * NJ + i] = 0;
      }
      for (i = 0; i < NX; ++i) xs[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NLP; ++i) LP[i][l] = lp[m * NLP + i];
      for (i = 0; i < NSCH; ++i) SCH[i][l] = sched[m * NSCH + i];
      meas[l] = measure[m] ? 1.0 : 0.0;
      if (s_curve) for (i = 0; i < NPP; ++i) PP[i][l] = task_data[m * ntask + 1 + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define two_arm_weld_FF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_weld_FF_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_weld_FF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_weld_FF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_weld_FF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_weld_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_weld_FF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; two_arm_weld_path_v(a, o); }
        else for (l = 0; l < W; ++l) {
          casadi_real d[9];
          cd_knots_eval(t, task_data + mem[l] * ntask, d, d + 3, d + 6);
          for (i = 0; i < 9; ++i) task[i][l] = d[i];
        }
        if (sens) {  /* the state before the sample, for the sensitivities */
          for (i = 0; i < NX; ++i) xs_prev[i] = xs[i];
          for (i = 0; i < NJ; ++i) u_prev[i] = tau[i];
        }
        { const cdv* a[13] = {&tv, &tcv, q, qd, wall_w, f_meas, &meas, xs, P, LP, task, SCH, Q0};
          cdv* o[6] = {tau_cmd, xs_next, ee_des, t_des, sig, task_des};
          law_v(a, o); }
        HOLD = cd_splat(0.0);
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < NJ; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_weld_FF_FINISH(l, 1, -1); continue; }
          for (i = 0; i < NJ; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * NJ + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          for (i = 0; i < NX; ++i) if (!(any_sat && anti_windup[i])) xs[i][l] = xs_next[i][l];
          HOLD[l] = any_sat ? 1.0 : 0.0;
        }
        if (!n_active) break;
        if (sens) {
          for (l = 0; l < W; ++l)
            for (i = 0; i < NJ; ++i) { SAT[i][l] = sat[i][l]; TMAX[i][l] = tau_max[mem[l] * NJ + i]; }
          { const cdv* a[18] = {y, xs_prev, u_prev, P, LP, WP, SCH, task, WX, Q0, qref, TMAX, &tv, &tcv, &meas, SAT,
                                &HOLD, tau};
            sens->sample(sens->ctx, m0, active, a); }
        }
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_weld_FF_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 9; ++i) *rw++ = task_des[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = tau[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = sat[i][l];
          for (i = 0; i < NSIG; ++i) *rw++ = sig[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) two_arm_weld_FF_acc_row(&acc[l], rw0, t, mpar + 6 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_weld_FF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
      if (sens) {  /* the step and its tangents in one */
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv};
        sens->step(sens->ctx, m0, a, y_new);
      } else {
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_weld_FF_cstep_v(a, o);
      }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_weld_FF_blame_divergence(s2l, &bad);
          two_arm_weld_FF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_weld_FF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of two_arm_weld_FF (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 18 minimal-state values, NR = 6 reference angles,
 * NQ = 9 coordinates, NS = 2 elbow sines, NT = 6 torques, 3 wrench values,
 * NP = 66 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as two_arm_weld_FF_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} two_arm_weld_FF_stepper_t;

CASADI_SYMBOL_EXPORT long long two_arm_weld_FF_stepper_sizes(long long* out)
{
  out[0] = sizeof(two_arm_weld_FF_stepper_t); out[1] = 18; out[2] = 6; out[3] = 9; out[4] = 2;
  out[5] = 6; out[6] = 66; out[7] = 8; out[8] = 41; out[9] = 38;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of two_arm_weld_FF over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what two_arm_weld_FF_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long two_arm_weld_FF_stepper_init_v(two_arm_weld_FF_stepper_t* c)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 2, NP = 66 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], qref[NR], q[NQ], qd[NQ], s2[NS], P[NP];
    long long mem[W];
    int l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      mem[l] = m;
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
    }
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_weld_FF_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = two_arm_weld_FF_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long two_arm_weld_FF_stepper_step_v(two_arm_weld_FF_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 2, NT = 6, NP = 66,
         NWP = 8 };
  long long m0, n_failed = 0;
  (void)rec;  /* the outputs row has no lane kernel: coopdyn records single members only */
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NR], q[NQ], qd[NQ], s2[NS], tau[NT], P[NP], WP[NWP], WX[3];
    cdv dtv = cd_splat(c->dt);
    long long mem[W], st[W], bad[W], s;
    int active[W], ran[W], n_active = 0, l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      const casadi_real *tin = c->tau_in + m * NT, *tm = c->tau_max + m * NT;
      int finite = 1;
      mem[l] = m; st[l] = 0; bad[l] = -1;
      active[l] = m0 + l < c->n_mem && !c->status[m];
      if (m0 + l < c->n_mem && c->status[m]) ++n_failed;
      for (i = 0; i < NT; ++i) {
        casadi_real v = tin[i];
        if (!isfinite(v)) finite = 0;
        tau[i][l] = !c->clip ? v : (v > tm[i] ? tm[i] : (v < -tm[i] ? -tm[i] : v));
      }
      if (active[l] && !finite) { c->status[m] = 5; c->bad[m] = -1; ++n_failed; active[l] = 0; }
      if (active[l]) {
        ++n_active;
        for (i = 0; i < NT; ++i) c->tau[m * NT + i] = tau[i][l];
      }
      ran[l] = active[l];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NS; ++i) s2[i][l] = c->s2[m * NS + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
    }
    if (!n_active || !advance) continue;
    for (s = 0; s < c->n_sub && n_active; ++s) {
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_weld_FF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = two_arm_weld_FF_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_weld_FF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = two_arm_weld_FF_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
        if (st[l]) { active[l] = 0; --n_active; }
        else for (i = 0; i < NR; ++i) qref[i][l] = q[i][l];
      }
    }
    for (l = 0; l < W; ++l) {
      long long m = mem[l];
      if (!ran[l]) continue;
      for (i = 0; i < NY; ++i) c->y[m * NY + i] = y[i][l];
      for (i = 0; i < NR; ++i) c->qref[m * NR + i] = qref[i][l];
      c->t[m] = (casadi_real)c->k[m] * c->dt;
      if (st[l]) { c->status[m] = st[l]; c->bad[m] = bad[l]; ++n_failed; }
    }
  }
  return n_failed;
}

/* As two_arm_weld_FF_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void two_arm_weld_FF_stepper_observe_v(two_arm_weld_FF_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NT = 6, NP = 66, NWP = 8, NROW = 38 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv y[NY], qref[NR], tau[NT], P[NP], WP[NWP], WX[3], row[NROW];
    int l, i;
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NR; ++i) qref[i][l] = c->qref[m * NR + i];
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
    }
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_weld_FF_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of a control law for every running member of a two_arm_weld_FF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_weld_FF_fmeas), the path (two_arm_weld_path) and the law's lane kernel law->f_v. lp (law->nlp),
 * sched (NSCH), task_data (ntask) and q0 (NT) are shared; xs (n, NX) holds the law's states, member-major.
 * Outputs, member-major, written for running members only (status 0): law_tau (n, NT), xs_next
 * (n, NX), t_des (n, NL), ee_des (n, NEE), task (n, 9): the law's desired pose, velocity and
 * acceleration (its published targets, else the task's), as the controlled run records them.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_weld_FF_law_sample_v(two_arm_weld_FF_stepper_t* c, const cd_law_t* law, long long measure, const casadi_real* lp,
    const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* q0, const casadi_real* xs,
    casadi_real* law_tau, casadi_real* xs_next, casadi_real* t_des, casadi_real* ee_des, casadi_real* task_out)
{
  enum { W = CD_LANES, NY = 18, NQ = 9, NT = 6, NP = 66, NWP = 8, NL = 3,
         NF = 6, NEE = 2 * 2, NSCH = 8, NPP = 7 };
  const int s_curve = ntask == NPP + 1;
  const long long NX = law->nx, NLP = law->nlp, NSIG = law->nsig;
  cd_law_v_fn law_v = (cd_law_v_fn)law->f_v;
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, tcv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], XS[NX > 0 ? NX : 1], LP[NLP > 0 ? NLP : 1], SCH[NSCH], PP[NPP];
    cdv Q0[NT], meas = cd_splat(measure ? 1.0 : 0.0);
    cdv wall_f[2 * 1], wall_w[3], wall_p[2 * 1], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], xn[NX > 0 ? NX : 1], td[NL > 0 ? NL : 1], ee[NEE], sig[NSIG > 0 ? NSIG : 1], task[9], tgt[9];
    int l, any = 0;
    long long i;
    for (i = 0; i < NLP; ++i) LP[i] = cd_splat(lp[i]);
    for (i = 0; i < NSCH; ++i) SCH[i] = cd_splat(sched[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(s_curve ? task_data[1 + i] : 0.0);
    for (i = 0; i < NT; ++i) Q0[i] = cd_splat(q0[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      tcv[l] = c->dt * (casadi_real)c->n_sub;
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NX; ++i) XS[i][l] = xs[m * NX + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      two_arm_weld_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      two_arm_weld_FF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; two_arm_weld_path_v(a, o); }
    else for (l = 0; l < W; ++l) {
      casadi_real d[9];
      cd_knots_eval(tv[l], task_data, d, d + 3, d + 6);
      for (i = 0; i < 9; ++i) task[i][l] = d[i];
    }
    { const cdv* a[13] = {&tv, &tcv, q, qd, wall_w, f_meas, &meas, XS, P, LP, task, SCH, Q0};
      cdv* o[6] = {tau_cmd, xn, ee, td, sig, tgt};
      law_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NX; ++i) xs_next[m * NX + i] = xn[i][l];
      for (i = 0; i < NL; ++i) t_des[m * NL + i] = td[i][l];
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 9; ++i) task_out[m * 9 + i] = tgt[i][l];
    }
  }
}

CASADI_SYMBOL_EXPORT int two_arm_weld_FF_batch_lanes(void) { return CD_LANES; }
