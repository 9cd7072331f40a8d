/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'aoc' (aoc.py, sha256 aaa6b41fa2a74ae7) for system 'two_arm_bar'. SIMD lanes.
 * inputs hash 88a8468d94ef606b; regenerated from derive/ and the law file. */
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

void two_arm_bar_law_aoc_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100;
  a0 = arg[2][0];
  a1 = cd_vcos(a0);
  a2 = arg[8][2];
  a3 = a1 * a2;
  a4 = arg[2][1];
  a4 = a0 + a4;
  a5 = cd_vcos(a4);
  a6 = arg[8][3];
  a7 = a5 * a6;
  a8 = a3 + a7;
  a9 = arg[2][6];
  a10 = cd_vcos(a9);
  a11 = arg[8][12];
  a12 = a10 * a11;
  a13 = cd_vsin(a9);
  a14 = arg[8][13];
  a15 = a13 * a14;
  a12 = a12 - a15;
  a15 = a13 * a11;
  a16 = a10 * a14;
  a15 = a15 + a16;
  a16 = arg[8][33];
  a17 = a13 * a16;
  a18 = arg[8][34];
  a19 = a10 * a18;
  a17 = a17 + a19;
  a19 = a15 + a17;
  a20 = cd_splat(2.0);
  a19 = a19 / a20;
  a21 = a15 * a15;
  a22 = a12 * a12;
  a21 = a21 + a22;
  a22 = a17 * a17;
  a21 = a21 + a22;
  a10 = a10 * a16;
  a13 = a13 * a18;
  a10 = a10 - a13;
  a13 = a10 * a10;
  a21 = a21 + a13;
  a13 = a19 * a19;
  a13 = cd_splat(2.0) * a13;
  a22 = a12 + a10;
  a22 = a22 / a20;
  a20 = a22 * a22;
  a20 = cd_splat(2.0) * a20;
  a13 = a13 + a20;
  a21 = a21 - a13;
  a13 = a19 / a21;
  a20 = a12 * a13;
  a23 = a22 * a13;
  a20 = a20 - a23;
  a24 = arg[8][42];
  a4 = cd_vsin(a4);
  a6 = a6 * a4;
  a25 = a6 * a8;
  a0 = cd_vsin(a0);
  a26 = a2 * a0;
  a27 = a26 + a6;
  a28 = a27 * a7;
  a25 = a25 - a28;
  a28 = a7 / a25;
  a29 = arg[8][6];
  a30 = arg[8][8];
  a31 = a30 * a30;
  a32 = arg[8][4];
  a33 = a1 * a1;
  a34 = a32 * a33;
  a35 = a31 * a34;
  a29 = a29 + a35;
  a35 = arg[8][9];
  a36 = a35 * a35;
  a34 = a34 * a36;
  a29 = a29 + a34;
  a34 = a0 * a0;
  a37 = a32 * a34;
  a31 = a31 * a37;
  a29 = a29 + a31;
  a36 = a36 * a37;
  a29 = a29 + a36;
  a36 = a2 * a2;
  a37 = arg[8][5];
  a36 = a36 * a37;
  a33 = a33 * a36;
  a29 = a29 + a33;
  a34 = a34 * a36;
  a29 = a29 + a34;
  a34 = arg[8][11];
  a36 = a37 * a4;
  a33 = a34 * a36;
  a31 = a3 * a33;
  a38 = cd_splat(2.0) * a31;
  a29 = a29 - a38;
  a38 = arg[8][10];
  a39 = a5 * a37;
  a40 = a38 * a39;
  a41 = a3 * a40;
  a42 = cd_splat(2.0) * a41;
  a29 = a29 + a42;
  a39 = a34 * a39;
  a42 = a26 * a39;
  a43 = cd_splat(2.0) * a42;
  a29 = a29 + a43;
  a36 = a38 * a36;
  a43 = a26 * a36;
  a44 = cd_splat(2.0) * a43;
  a29 = a29 + a44;
  a44 = arg[8][7];
  a45 = a38 * a38;
  a46 = a5 * a5;
  a46 = a46 * a37;
  a47 = a45 * a46;
  a44 = a44 + a47;
  a47 = a34 * a34;
  a46 = a46 * a47;
  a44 = a44 + a46;
  a46 = a4 * a4;
  a46 = a37 * a46;
  a45 = a45 * a46;
  a44 = a44 + a45;
  a47 = a47 * a46;
  a44 = a44 + a47;
  a29 = a29 + a44;
  a47 = arg[8][19];
  a29 = a29 + a47;
  a47 = a28 * a29;
  a46 = a8 / a25;
  a41 = a41 - a31;
  a41 = a41 + a42;
  a41 = a41 + a43;
  a41 = a41 + a44;
  a43 = a46 * a41;
  a47 = a47 - a43;
  a43 = a47 * a28;
  a42 = a28 * a41;
  a31 = arg[8][20];
  a44 = a44 + a31;
  a31 = a46 * a44;
  a42 = a42 - a31;
  a31 = a42 * a46;
  a43 = a43 - a31;
  a31 = a24 + a43;
  a45 = arg[2][2];
  a48 = arg[2][3];
  a48 = a45 + a48;
  a49 = cd_vcos(a48);
  a50 = arg[8][24];
  a51 = a49 * a50;
  a48 = cd_vsin(a48);
  a50 = a50 * a48;
  a52 = cd_vcos(a45);
  a53 = arg[8][23];
  a54 = a52 * a53;
  a55 = a54 + a51;
  a56 = a50 * a55;
  a45 = cd_vsin(a45);
  a57 = a53 * a45;
  a58 = a57 + a50;
  a59 = a58 * a51;
  a56 = a56 - a59;
  a59 = a51 / a56;
  a60 = arg[8][27];
  a61 = arg[8][29];
  a62 = a61 * a61;
  a63 = arg[8][25];
  a64 = a52 * a52;
  a65 = a63 * a64;
  a66 = a62 * a65;
  a60 = a60 + a66;
  a66 = arg[8][30];
  a67 = a66 * a66;
  a65 = a65 * a67;
  a60 = a60 + a65;
  a65 = a45 * a45;
  a68 = a63 * a65;
  a62 = a62 * a68;
  a60 = a60 + a62;
  a67 = a67 * a68;
  a60 = a60 + a67;
  a67 = a53 * a53;
  a68 = arg[8][26];
  a67 = a67 * a68;
  a64 = a64 * a67;
  a60 = a60 + a64;
  a65 = a65 * a67;
  a60 = a60 + a65;
  a65 = arg[8][32];
  a67 = a68 * a48;
  a64 = a65 * a67;
  a62 = a54 * a64;
  a69 = cd_splat(2.0) * a62;
  a60 = a60 - a69;
  a69 = arg[8][31];
  a70 = a49 * a68;
  a71 = a69 * a70;
  a72 = a54 * a71;
  a73 = cd_splat(2.0) * a72;
  a60 = a60 + a73;
  a70 = a65 * a70;
  a73 = a57 * a70;
  a74 = cd_splat(2.0) * a73;
  a60 = a60 + a74;
  a67 = a69 * a67;
  a74 = a57 * a67;
  a75 = cd_splat(2.0) * a74;
  a60 = a60 + a75;
  a75 = arg[8][28];
  a76 = a69 * a69;
  a77 = a49 * a49;
  a77 = a77 * a68;
  a78 = a76 * a77;
  a75 = a75 + a78;
  a78 = a65 * a65;
  a77 = a77 * a78;
  a75 = a75 + a77;
  a77 = a48 * a48;
  a77 = a68 * a77;
  a76 = a76 * a77;
  a75 = a75 + a76;
  a78 = a78 * a77;
  a75 = a75 + a78;
  a60 = a60 + a75;
  a78 = arg[8][40];
  a60 = a60 + a78;
  a78 = a59 * a60;
  a77 = a55 / a56;
  a72 = a72 - a62;
  a72 = a72 + a73;
  a72 = a72 + a74;
  a72 = a72 + a75;
  a74 = a77 * a72;
  a78 = a78 - a74;
  a74 = a78 * a59;
  a73 = a59 * a72;
  a62 = arg[8][41];
  a75 = a75 + a62;
  a62 = a77 * a75;
  a73 = a73 - a62;
  a62 = a73 * a77;
  a74 = a74 - a62;
  a31 = a31 + a74;
  a62 = arg[10][6];
  a76 = arg[9][2];
  a79 = arg[10][3];
  a80 = arg[3][4];
  a80 = a79 - a80;
  a80 = a76 * a80;
  a81 = arg[9][1];
  a82 = arg[10][0];
  a83 = arg[2][4];
  a83 = a82 - a83;
  a83 = a81 * a83;
  a80 = a80 + a83;
  a83 = arg[4][0];
  a80 = a80 + a83;
  a84 = arg[9][0];
  a80 = a80 / a84;
  a80 = a62 + a80;
  a31 = a31 * a80;
  a85 = a6 / a25;
  a47 = a47 * a85;
  a25 = a27 / a25;
  a42 = a42 * a25;
  a47 = a47 - a42;
  a42 = a50 / a56;
  a78 = a78 * a42;
  a56 = a58 / a56;
  a73 = a73 * a56;
  a78 = a78 - a73;
  a73 = a47 + a78;
  a86 = arg[10][7];
  a87 = arg[10][4];
  a88 = arg[3][5];
  a88 = a87 - a88;
  a88 = a76 * a88;
  a89 = arg[10][1];
  a90 = arg[2][5];
  a90 = a89 - a90;
  a90 = a81 * a90;
  a88 = a88 + a90;
  a90 = arg[4][1];
  a88 = a88 + a90;
  a88 = a88 / a84;
  a88 = a86 + a88;
  a73 = a73 * a88;
  a31 = a31 + a73;
  a73 = a47 * a12;
  a91 = a43 * a15;
  a73 = a73 - a91;
  a91 = a78 * a10;
  a92 = a74 * a17;
  a91 = a91 - a92;
  a73 = a73 + a91;
  a91 = arg[10][8];
  a92 = cd_splat(0.0);
  a93 = arg[9][3];
  a94 = cd_b2d(a92 < a93);
  a93 = cd_vif0(a94, a93);
  a94 = cd_b2d(a94 == cd_splat(0.0));
  a95 = arg[8][43];
  a96 = a95 / a24;
  a96 = cd_vsqrt(a96);
  a94 = cd_vif0(a94, a96);
  a93 = a93 + a94;
  a93 = a93 * a93;
  a76 = a76 * a93;
  a94 = arg[10][5];
  a96 = arg[3][6];
  a97 = a94 - a96;
  a76 = a76 * a97;
  a81 = a81 * a93;
  a97 = arg[10][2];
  a9 = a97 - a9;
  a81 = a81 * a9;
  a76 = a76 + a81;
  a81 = arg[4][2];
  a76 = a76 + a81;
  a84 = a84 * a93;
  a76 = a76 / a84;
  a76 = a91 + a76;
  a73 = a73 * a76;
  a31 = a31 + a73;
  a73 = a1 * a35;
  a84 = arg[8][44];
  a73 = a73 * a84;
  a73 = a73 * a32;
  a93 = arg[8][45];
  a9 = a93 * a32;
  a9 = a30 * a9;
  a1 = a1 * a9;
  a73 = a73 - a1;
  a1 = cd_splat(2.0) * a5;
  a1 = a1 * a38;
  a1 = a1 * a2;
  a1 = a1 * a37;
  a1 = a1 * a0;
  a9 = arg[3][0];
  a1 = a1 * a9;
  a98 = arg[3][1];
  a1 = a1 * a98;
  a73 = a73 + a1;
  a1 = a5 * a38;
  a1 = a1 * a2;
  a1 = a1 * a37;
  a1 = a1 * a0;
  a99 = a98 * a98;
  a1 = a1 * a99;
  a73 = a73 + a1;
  a1 = a5 * a34;
  a100 = a1 * a84;
  a100 = a100 * a37;
  a73 = a73 + a100;
  a30 = a30 * a84;
  a30 = a30 * a32;
  a30 = a30 * a0;
  a73 = a73 + a30;
  a35 = a35 * a93;
  a35 = a35 * a32;
  a35 = a35 * a0;
  a73 = a73 + a35;
  a35 = a38 * a84;
  a35 = a35 * a37;
  a35 = a35 * a4;
  a73 = a73 + a35;
  a35 = a34 * a93;
  a35 = a35 * a37;
  a35 = a35 * a4;
  a73 = a73 + a35;
  a2 = a84 * a2;
  a2 = a2 * a37;
  a2 = a2 * a0;
  a73 = a73 + a2;
  a2 = a93 * a37;
  a0 = a3 * a2;
  a73 = a73 - a0;
  a0 = a9 * a98;
  a0 = cd_splat(2.0) * a0;
  a35 = a0 * a33;
  a35 = a35 * a26;
  a73 = a73 - a35;
  a35 = a33 * a26;
  a35 = a35 * a99;
  a73 = a73 - a35;
  a35 = a3 * a99;
  a32 = a39 * a35;
  a73 = a73 - a32;
  a32 = a3 * a0;
  a30 = a39 * a32;
  a73 = a73 - a30;
  a35 = a36 * a35;
  a73 = a73 - a35;
  a32 = a36 * a32;
  a73 = a73 - a32;
  a32 = a38 * a2;
  a5 = a5 * a32;
  a73 = a73 - a5;
  a32 = arg[8][17];
  a32 = a32 * a9;
  a73 = a73 + a32;
  a32 = a28 * a73;
  a37 = a84 * a37;
  a1 = a1 * a37;
  a38 = a38 * a37;
  a38 = a4 * a38;
  a1 = a1 + a38;
  a34 = a34 * a2;
  a4 = a4 * a34;
  a1 = a1 + a4;
  a9 = a9 * a9;
  a26 = a26 * a9;
  a33 = a26 * a33;
  a1 = a1 + a33;
  a40 = a26 * a40;
  a1 = a1 - a40;
  a3 = a3 * a9;
  a39 = a39 * a3;
  a1 = a1 + a39;
  a36 = a36 * a3;
  a1 = a1 + a36;
  a1 = a1 - a5;
  a5 = arg[8][18];
  a5 = a5 * a98;
  a1 = a1 + a5;
  a5 = a46 * a1;
  a32 = a32 - a5;
  a5 = a7 * a0;
  a98 = a7 * a9;
  a5 = a5 + a98;
  a98 = a7 * a99;
  a5 = a5 + a98;
  a5 = a5 + a3;
  a3 = a43 * a5;
  a0 = a0 * a6;
  a0 = a0 + a26;
  a9 = a6 * a9;
  a0 = a0 + a9;
  a99 = a6 * a99;
  a0 = a0 + a99;
  a99 = a47 * a0;
  a3 = a3 + a99;
  a32 = a32 + a3;
  a96 = a96 * a96;
  a3 = a96 * a12;
  a99 = a43 * a3;
  a9 = a96 * a15;
  a26 = a47 * a9;
  a99 = a99 + a26;
  a32 = a32 - a99;
  a99 = a52 * a66;
  a99 = a99 * a84;
  a99 = a99 * a63;
  a26 = a93 * a63;
  a26 = a61 * a26;
  a52 = a52 * a26;
  a99 = a99 - a52;
  a52 = cd_splat(2.0) * a49;
  a52 = a52 * a69;
  a52 = a52 * a53;
  a52 = a52 * a68;
  a52 = a52 * a45;
  a26 = arg[3][2];
  a52 = a52 * a26;
  a98 = arg[3][3];
  a52 = a52 * a98;
  a99 = a99 + a52;
  a52 = a49 * a69;
  a52 = a52 * a53;
  a52 = a52 * a68;
  a52 = a52 * a45;
  a36 = a98 * a98;
  a52 = a52 * a36;
  a99 = a99 + a52;
  a52 = a49 * a65;
  a39 = a52 * a84;
  a39 = a39 * a68;
  a99 = a99 + a39;
  a61 = a61 * a84;
  a61 = a61 * a63;
  a61 = a61 * a45;
  a99 = a99 + a61;
  a66 = a66 * a93;
  a66 = a66 * a63;
  a66 = a66 * a45;
  a99 = a99 + a66;
  a66 = a69 * a84;
  a66 = a66 * a68;
  a66 = a66 * a48;
  a99 = a99 + a66;
  a66 = a65 * a93;
  a66 = a66 * a68;
  a66 = a66 * a48;
  a99 = a99 + a66;
  a53 = a84 * a53;
  a53 = a53 * a68;
  a53 = a53 * a45;
  a99 = a99 + a53;
  a53 = a93 * a68;
  a45 = a54 * a53;
  a99 = a99 - a45;
  a45 = a26 * a98;
  a45 = cd_splat(2.0) * a45;
  a66 = a45 * a64;
  a66 = a66 * a57;
  a99 = a99 - a66;
  a66 = a64 * a57;
  a66 = a66 * a36;
  a99 = a99 - a66;
  a66 = a54 * a36;
  a63 = a70 * a66;
  a99 = a99 - a63;
  a63 = a54 * a45;
  a61 = a70 * a63;
  a99 = a99 - a61;
  a66 = a67 * a66;
  a99 = a99 - a66;
  a63 = a67 * a63;
  a99 = a99 - a63;
  a63 = a69 * a53;
  a49 = a49 * a63;
  a99 = a99 - a49;
  a63 = arg[8][38];
  a63 = a63 * a26;
  a99 = a99 + a63;
  a63 = a59 * a99;
  a68 = a84 * a68;
  a52 = a52 * a68;
  a69 = a69 * a68;
  a69 = a48 * a69;
  a52 = a52 + a69;
  a65 = a65 * a53;
  a48 = a48 * a65;
  a52 = a52 + a48;
  a26 = a26 * a26;
  a57 = a57 * a26;
  a64 = a57 * a64;
  a52 = a52 + a64;
  a71 = a57 * a71;
  a52 = a52 - a71;
  a54 = a54 * a26;
  a70 = a70 * a54;
  a52 = a52 + a70;
  a67 = a67 * a54;
  a52 = a52 + a67;
  a52 = a52 - a49;
  a49 = arg[8][39];
  a49 = a49 * a98;
  a52 = a52 + a49;
  a49 = a77 * a52;
  a63 = a63 - a49;
  a49 = a51 * a45;
  a98 = a51 * a26;
  a49 = a49 + a98;
  a98 = a51 * a36;
  a49 = a49 + a98;
  a49 = a49 + a54;
  a54 = a74 * a49;
  a45 = a45 * a50;
  a45 = a45 + a57;
  a26 = a50 * a26;
  a45 = a45 + a26;
  a36 = a50 * a36;
  a45 = a45 + a36;
  a36 = a78 * a45;
  a54 = a54 + a36;
  a63 = a63 + a54;
  a54 = a96 * a10;
  a36 = a74 * a54;
  a96 = a96 * a17;
  a26 = a78 * a96;
  a36 = a36 + a26;
  a63 = a63 - a36;
  a36 = a32 + a63;
  a31 = a31 + a36;
  a84 = a24 * a84;
  a31 = a31 - a84;
  a31 = a31 - a83;
  a20 = a20 * a31;
  a83 = cd_splat(0.5);
  a84 = a22 / a21;
  a22 = a22 * a84;
  a22 = a83 + a22;
  a36 = a12 * a84;
  a36 = a22 - a36;
  a29 = a85 * a29;
  a26 = a25 * a41;
  a29 = a29 - a26;
  a28 = a29 * a28;
  a41 = a85 * a41;
  a44 = a25 * a44;
  a41 = a41 - a44;
  a46 = a41 * a46;
  a28 = a28 - a46;
  a60 = a42 * a60;
  a46 = a56 * a72;
  a60 = a60 - a46;
  a59 = a60 * a59;
  a72 = a42 * a72;
  a75 = a56 * a75;
  a72 = a72 - a75;
  a77 = a72 * a77;
  a59 = a59 - a77;
  a77 = a28 + a59;
  a77 = a77 * a80;
  a29 = a29 * a85;
  a41 = a41 * a25;
  a29 = a29 - a41;
  a41 = a24 + a29;
  a60 = a60 * a42;
  a72 = a72 * a56;
  a60 = a60 - a72;
  a41 = a41 + a60;
  a41 = a41 * a88;
  a77 = a77 + a41;
  a41 = a29 * a12;
  a72 = a28 * a15;
  a41 = a41 - a72;
  a72 = a60 * a10;
  a75 = a59 * a17;
  a72 = a72 - a75;
  a41 = a41 + a72;
  a41 = a41 * a76;
  a77 = a77 + a41;
  a85 = a85 * a73;
  a25 = a25 * a1;
  a85 = a85 - a25;
  a5 = a28 * a5;
  a0 = a29 * a0;
  a5 = a5 + a0;
  a85 = a85 + a5;
  a3 = a28 * a3;
  a9 = a29 * a9;
  a3 = a3 + a9;
  a85 = a85 - a3;
  a42 = a42 * a99;
  a56 = a56 * a52;
  a42 = a42 - a56;
  a49 = a59 * a49;
  a45 = a60 * a45;
  a49 = a49 + a45;
  a42 = a42 + a49;
  a54 = a59 * a54;
  a96 = a60 * a96;
  a54 = a54 + a96;
  a42 = a42 - a54;
  a54 = a85 + a42;
  a77 = a77 + a54;
  a24 = a24 * a93;
  a77 = a77 - a24;
  a77 = a77 - a90;
  a36 = a36 * a77;
  a20 = a20 + a36;
  a36 = a12 / a21;
  a36 = a36 - a84;
  a28 = a12 * a28;
  a43 = a15 * a43;
  a28 = a28 - a43;
  a59 = a10 * a59;
  a74 = a17 * a74;
  a59 = a59 - a74;
  a74 = a28 + a59;
  a74 = a74 * a80;
  a29 = a12 * a29;
  a47 = a15 * a47;
  a29 = a29 - a47;
  a60 = a10 * a60;
  a78 = a17 * a78;
  a60 = a60 - a78;
  a78 = a29 + a60;
  a78 = a78 * a88;
  a74 = a74 + a78;
  a29 = a29 * a12;
  a28 = a28 * a15;
  a29 = a29 - a28;
  a95 = a95 + a29;
  a60 = a60 * a10;
  a59 = a59 * a17;
  a60 = a60 - a59;
  a95 = a95 + a60;
  a95 = a95 * a76;
  a74 = a74 + a95;
  a85 = a12 * a85;
  a32 = a15 * a32;
  a85 = a85 - a32;
  a42 = a10 * a42;
  a63 = a17 * a63;
  a42 = a42 - a63;
  a85 = a85 + a42;
  a74 = a74 + a85;
  a74 = a74 - a81;
  a36 = a36 * a74;
  a20 = a20 + a36;
  a36 = a17 - a15;
  a12 = a10 - a12;
  a81 = a12 * a12;
  a85 = a36 * a36;
  a81 = a81 + a85;
  a81 = cd_vsqrt(a81);
  a36 = a36 / a81;
  a85 = arg[11][2];
  a42 = arg[11][1];
  a63 = cd_b2d(a92 < a42);
  a32 = arg[0][0];
  a95 = arg[11][0];
  a76 = a32 - a95;
  a76 = a76 / a42;
  a76 = cd_vfmax(a76, a92);
  a42 = cd_splat(1.0);
  a76 = cd_vfmin(a76, a42);
  a76 = cd_vif0(a63, a76);
  a63 = cd_b2d(a63 == cd_splat(0.0));
  a32 = cd_b2d(a32 < a95);
  a32 = cd_b2d(a32 == cd_splat(0.0));
  a32 = cd_vif0(a32, a42);
  a63 = cd_vif0(a63, a32);
  a76 = a76 + a63;
  a63 = arg[11][3];
  a63 = a63 - a85;
  a76 = a76 * a63;
  a85 = a85 + a76;
  a76 = arg[9][4];
  a12 = a12 / a81;
  a81 = a12 * a12;
  a63 = a36 * a36;
  a32 = a81 + a63;
  a32 = a32 + a81;
  a32 = a32 + a63;
  a63 = a12 / a32;
  a81 = arg[5][2];
  a81 = a63 * a81;
  a42 = arg[5][0];
  a63 = a63 * a42;
  a32 = a36 / a32;
  a42 = arg[5][1];
  a42 = a32 * a42;
  a63 = a63 + a42;
  a81 = a81 - a63;
  a63 = arg[5][3];
  a32 = a32 * a63;
  a81 = a81 + a32;
  a32 = a85 - a81;
  a76 = a76 * a32;
  a76 = a85 + a76;
  a63 = arg[9][5];
  a42 = arg[7][0];
  a95 = arg[1][0];
  a32 = a32 * a95;
  a32 = a42 + a32;
  a63 = a63 * a32;
  a76 = a76 + a63;
  a36 = a36 * a76;
  a20 = a20 - a36;
  a8 = a8 * a20;
  a63 = a19 * a13;
  a83 = a83 + a63;
  a63 = a15 * a13;
  a63 = a83 - a63;
  a63 = a63 * a31;
  a95 = a15 * a84;
  a19 = a19 * a84;
  a95 = a95 - a19;
  a95 = a95 * a77;
  a63 = a63 + a95;
  a15 = a15 / a21;
  a15 = a13 - a15;
  a15 = a15 * a74;
  a63 = a63 + a15;
  a12 = a12 * a76;
  a63 = a63 - a12;
  a27 = a27 * a63;
  a8 = a8 - a27;
  res[0][0] = a8;
  a7 = a7 * a20;
  a6 = a6 * a63;
  a7 = a7 - a6;
  res[0][1] = a7;
  a7 = a10 * a13;
  a7 = a7 - a23;
  a7 = a7 * a31;
  a23 = a10 * a84;
  a22 = a22 - a23;
  a22 = a22 * a77;
  a7 = a7 + a22;
  a10 = a10 / a21;
  a10 = a10 - a84;
  a10 = a10 * a74;
  a7 = a7 + a10;
  a7 = a7 + a36;
  a55 = a55 * a7;
  a36 = a17 * a13;
  a83 = a83 - a36;
  a83 = a83 * a31;
  a84 = a17 * a84;
  a84 = a84 - a19;
  a84 = a84 * a77;
  a83 = a83 + a84;
  a17 = a17 / a21;
  a13 = a13 - a17;
  a13 = a13 * a74;
  a83 = a83 + a13;
  a83 = a83 + a12;
  a58 = a58 * a83;
  a55 = a55 - a58;
  res[0][2] = a55;
  a51 = a51 * a7;
  a50 = a50 * a83;
  a51 = a51 - a50;
  res[0][3] = a51;
  a51 = arg[6][0];
  a51 = cd_b2d(a51 != a92);
  a32 = cd_vif0(a51, a32);
  a92 = cd_b2d(a51 == cd_splat(0.0));
  a42 = cd_vif0(a92, a42);
  a32 = a32 + a42;
  res[1][0] = a32;
  a32 = cd_vcos(a97);
  a42 = a32 * a11;
  a50 = cd_vsin(a97);
  a83 = a50 * a14;
  a42 = a42 - a83;
  a42 = a82 + a42;
  res[2][0] = a42;
  a11 = a50 * a11;
  a14 = a32 * a14;
  a11 = a11 + a14;
  a11 = a89 + a11;
  res[2][1] = a11;
  a11 = a32 * a16;
  a14 = a50 * a18;
  a11 = a11 - a14;
  a11 = a82 + a11;
  res[2][2] = a11;
  a50 = a50 * a16;
  a32 = a32 * a18;
  a50 = a50 + a32;
  a50 = a89 + a50;
  res[2][3] = a50;
  res[3][0] = a85;
  a51 = cd_vif0(a51, a81);
  a81 = cd_splat(NAN);
  a92 = cd_vif0(a92, a81);
  a51 = a51 + a92;
  res[4][0] = a51;
  res[5][0] = a82;
  res[5][1] = a89;
  res[5][2] = a97;
  res[5][3] = a79;
  res[5][4] = a87;
  res[5][5] = a94;
  res[5][6] = a62;
  res[5][7] = a86;
  res[5][8] = a91;
}

CASADI_SYMBOL_EXPORT int two_arm_bar_law_aoc_lanes(void) { return CD_LANES; }
