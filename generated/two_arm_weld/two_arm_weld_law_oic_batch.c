/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'oic' (oic.py, sha256 3979989b0f79f577) for system 'two_arm_weld'. SIMD lanes.
 * inputs hash 571064b7fedd7ecf; regenerated from derive/ and the law file. */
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

void two_arm_weld_law_oic_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99;
  a0 = arg[8][1];
  a1 = arg[8][11];
  a2 = arg[2][0];
  a3 = cd_vsin(a2);
  a4 = a1 * a3;
  a4 = a0 + a4;
  a5 = arg[8][12];
  a6 = cd_vcos(a2);
  a7 = a5 * a6;
  a4 = a4 + a7;
  a4 = a4 - a0;
  a7 = arg[8][5];
  a8 = arg[8][64];
  a9 = arg[3][0];
  a10 = a9 * a9;
  a11 = arg[8][0];
  a1 = a1 * a6;
  a1 = a11 + a1;
  a5 = a5 * a3;
  a1 = a1 - a5;
  a1 = a1 - a11;
  a5 = a10 * a1;
  a5 = a8 + a5;
  a5 = a7 * a5;
  a5 = a4 * a5;
  a12 = arg[8][65];
  a13 = a10 * a4;
  a13 = a12 + a13;
  a13 = a7 * a13;
  a13 = a1 * a13;
  a5 = a5 - a13;
  a13 = arg[8][2];
  a14 = a13 * a3;
  a14 = a0 + a14;
  a15 = arg[8][13];
  a16 = arg[2][1];
  a2 = a2 + a16;
  a16 = cd_vsin(a2);
  a17 = a15 * a16;
  a17 = a14 + a17;
  a18 = arg[8][14];
  a19 = cd_vcos(a2);
  a20 = a18 * a19;
  a17 = a17 + a20;
  a20 = a17 - a0;
  a21 = arg[8][6];
  a10 = a10 * a13;
  a22 = a10 * a6;
  a22 = a8 + a22;
  a23 = arg[3][1];
  a24 = a9 + a23;
  a25 = a24 * a24;
  a13 = a13 * a6;
  a13 = a11 + a13;
  a15 = a15 * a19;
  a15 = a13 + a15;
  a18 = a18 * a16;
  a15 = a15 - a18;
  a18 = a15 - a13;
  a6 = a25 * a18;
  a6 = a22 + a6;
  a6 = a21 * a6;
  a26 = a20 * a6;
  a15 = a15 - a11;
  a10 = a10 * a3;
  a10 = a12 + a10;
  a17 = a17 - a14;
  a3 = a25 * a17;
  a3 = a10 + a3;
  a3 = a21 * a3;
  a27 = a15 * a3;
  a26 = a26 - a27;
  a5 = a5 + a26;
  a26 = arg[8][3];
  a27 = a26 * a16;
  a27 = a14 + a27;
  a28 = arg[8][15];
  a29 = arg[2][2];
  a2 = a2 + a29;
  a29 = cd_vsin(a2);
  a30 = a28 * a29;
  a30 = a27 + a30;
  a31 = arg[8][16];
  a2 = cd_vcos(a2);
  a32 = a31 * a2;
  a30 = a30 + a32;
  a32 = a30 - a0;
  a33 = arg[8][7];
  a25 = a25 * a26;
  a34 = a25 * a19;
  a22 = a22 + a34;
  a34 = arg[3][2];
  a24 = a24 + a34;
  a24 = a24 * a24;
  a26 = a26 * a19;
  a26 = a13 + a26;
  a28 = a28 * a2;
  a28 = a26 + a28;
  a31 = a31 * a29;
  a28 = a28 - a31;
  a31 = a28 - a26;
  a19 = a24 * a31;
  a19 = a22 + a19;
  a19 = a33 * a19;
  a35 = a32 * a19;
  a36 = a28 - a11;
  a25 = a25 * a16;
  a10 = a10 + a25;
  a25 = a30 - a27;
  a16 = a24 * a25;
  a16 = a10 + a16;
  a16 = a33 * a16;
  a37 = a36 * a16;
  a35 = a35 - a37;
  a5 = a5 + a35;
  a35 = arg[8][22];
  a35 = a35 * a9;
  a5 = a5 + a35;
  a1 = a1 * a1;
  a4 = a4 * a4;
  a1 = a1 + a4;
  a7 = a7 * a1;
  a1 = arg[8][8];
  a7 = a7 + a1;
  a1 = a15 * a15;
  a4 = a20 * a20;
  a1 = a1 + a4;
  a1 = a21 * a1;
  a7 = a7 + a1;
  a1 = arg[8][9];
  a7 = a7 + a1;
  a4 = a36 * a36;
  a35 = a32 * a32;
  a4 = a4 + a35;
  a4 = a33 * a4;
  a7 = a7 + a4;
  a4 = arg[8][10];
  a7 = a7 + a4;
  a35 = arg[8][25];
  a7 = a7 + a35;
  a35 = arg[8][4];
  a9 = a35 * a2;
  a26 = a26 + a9;
  a37 = a26 - a13;
  a38 = a37 - a9;
  a39 = a35 * a29;
  a27 = a27 + a39;
  a0 = a27 - a0;
  a40 = a0 * a38;
  a27 = a27 - a14;
  a26 = a26 - a11;
  a11 = a9 - a26;
  a41 = a27 * a11;
  a40 = a40 + a41;
  a41 = a26 - a37;
  a42 = a39 * a41;
  a40 = a40 + a42;
  a38 = a38 / a40;
  a42 = arg[10][6];
  a43 = arg[9][2];
  a44 = arg[10][3];
  a45 = arg[3][6];
  a45 = a44 - a45;
  a45 = a43 * a45;
  a46 = arg[9][1];
  a47 = arg[10][0];
  a48 = arg[2][6];
  a48 = a47 - a48;
  a48 = a46 * a48;
  a45 = a45 + a48;
  a48 = arg[4][0];
  a45 = a45 + a48;
  a49 = arg[9][0];
  a45 = a45 / a49;
  a45 = a42 + a45;
  a50 = arg[2][8];
  a51 = cd_vsin(a50);
  a52 = arg[8][17];
  a53 = a51 * a52;
  a54 = cd_vcos(a50);
  a55 = arg[8][18];
  a56 = a54 * a55;
  a53 = a53 + a56;
  a56 = arg[10][8];
  a57 = cd_splat(0.0);
  a58 = arg[9][3];
  a59 = cd_b2d(a57 < a58);
  a58 = cd_vif0(a59, a58);
  a59 = cd_b2d(a59 == cd_splat(0.0));
  a60 = arg[8][63];
  a61 = arg[8][62];
  a62 = a60 / a61;
  a62 = cd_vsqrt(a62);
  a59 = cd_vif0(a59, a62);
  a58 = a58 + a59;
  a58 = a58 * a58;
  a59 = a43 * a58;
  a62 = arg[10][5];
  a63 = arg[3][8];
  a64 = a62 - a63;
  a59 = a59 * a64;
  a64 = a46 * a58;
  a65 = arg[10][2];
  a50 = a65 - a50;
  a64 = a64 * a50;
  a59 = a59 + a64;
  a64 = arg[4][2];
  a59 = a59 + a64;
  a58 = a49 * a58;
  a59 = a59 / a58;
  a59 = a56 + a59;
  a58 = a53 * a59;
  a58 = a45 - a58;
  a63 = a63 * a63;
  a50 = a54 * a52;
  a66 = a51 * a55;
  a50 = a50 - a66;
  a66 = a63 * a50;
  a58 = a58 - a66;
  a24 = a24 * a35;
  a2 = a24 * a2;
  a22 = a22 + a2;
  a22 = a8 - a22;
  a58 = a58 - a22;
  a38 = a38 * a58;
  a22 = a27 - a39;
  a22 = a22 / a40;
  a2 = arg[10][7];
  a35 = arg[10][4];
  a66 = arg[3][7];
  a66 = a35 - a66;
  a43 = a43 * a66;
  a66 = arg[10][1];
  a67 = arg[2][7];
  a67 = a66 - a67;
  a46 = a46 * a67;
  a43 = a43 + a46;
  a46 = arg[4][1];
  a43 = a43 + a46;
  a43 = a43 / a49;
  a43 = a2 + a43;
  a49 = a50 * a59;
  a49 = a43 + a49;
  a67 = a63 * a53;
  a49 = a49 - a67;
  a24 = a24 * a29;
  a10 = a10 + a24;
  a10 = a12 - a10;
  a49 = a49 - a10;
  a22 = a22 * a49;
  a38 = a38 + a22;
  a22 = a39 * a37;
  a10 = a27 * a9;
  a22 = a22 - a10;
  a22 = a22 / a40;
  a22 = a22 * a59;
  a38 = a38 + a22;
  a7 = a7 * a38;
  a15 = a15 * a18;
  a20 = a20 * a17;
  a15 = a15 + a20;
  a15 = a21 * a15;
  a15 = a15 + a1;
  a28 = a28 - a13;
  a13 = a36 * a28;
  a30 = a30 - a14;
  a14 = a32 * a30;
  a13 = a13 + a14;
  a13 = a33 * a13;
  a15 = a15 + a13;
  a15 = a15 + a4;
  a11 = a11 / a40;
  a11 = a11 * a58;
  a13 = a39 - a0;
  a13 = a13 / a40;
  a13 = a13 * a49;
  a11 = a11 + a13;
  a13 = a0 * a9;
  a14 = a39 * a26;
  a13 = a13 - a14;
  a13 = a13 / a40;
  a13 = a13 * a59;
  a11 = a11 + a13;
  a13 = a15 * a11;
  a7 = a7 + a13;
  a36 = a36 * a31;
  a32 = a32 * a25;
  a36 = a36 + a32;
  a36 = a33 * a36;
  a36 = a36 + a4;
  a41 = a41 / a40;
  a41 = a41 * a58;
  a58 = a0 - a27;
  a58 = a58 / a40;
  a58 = a58 * a49;
  a41 = a41 + a58;
  a58 = a27 * a26;
  a49 = a0 * a37;
  a58 = a58 - a49;
  a58 = a58 / a40;
  a58 = a58 * a59;
  a41 = a41 + a58;
  a58 = a36 * a41;
  a7 = a7 + a58;
  a5 = a5 - a7;
  a7 = arg[8][48];
  a58 = a51 * a7;
  a40 = arg[8][49];
  a49 = a54 * a40;
  a58 = a58 + a49;
  a49 = a53 + a58;
  a32 = cd_splat(2.0);
  a49 = a49 / a32;
  a13 = a53 * a53;
  a14 = a50 * a50;
  a13 = a13 + a14;
  a14 = cd_splat(1.0);
  a20 = a13 + a14;
  a22 = a58 * a58;
  a20 = a20 + a22;
  a54 = a54 * a7;
  a51 = a51 * a40;
  a54 = a54 - a51;
  a51 = a54 * a54;
  a20 = a20 + a51;
  a20 = a20 + a14;
  a10 = a49 * a49;
  a10 = cd_splat(2.0) * a10;
  a24 = a50 + a54;
  a24 = a24 / a32;
  a32 = a24 * a24;
  a32 = cd_splat(2.0) * a32;
  a10 = a10 + a32;
  a20 = a20 - a10;
  a32 = a49 / a20;
  a29 = a50 * a32;
  a67 = a24 * a32;
  a29 = a29 - a67;
  a68 = a61 * a45;
  a69 = a61 * a8;
  a68 = a68 - a69;
  a68 = a68 - a48;
  a29 = a29 * a68;
  a48 = cd_splat(0.5);
  a69 = a24 / a20;
  a70 = a24 * a69;
  a70 = a48 + a70;
  a71 = a50 * a69;
  a71 = a70 - a71;
  a72 = a61 * a43;
  a61 = a61 * a12;
  a72 = a72 - a61;
  a72 = a72 - a46;
  a71 = a71 * a72;
  a29 = a29 + a71;
  a71 = a50 / a20;
  a71 = a71 - a69;
  a60 = a60 * a59;
  a60 = a60 - a64;
  a71 = a71 * a60;
  a29 = a29 + a71;
  a13 = a13 + a22;
  a13 = a13 + a51;
  a13 = a13 - a10;
  a24 = a24 / a13;
  a10 = a50 / a13;
  a10 = a24 - a10;
  a51 = arg[11][3];
  a22 = arg[11][1];
  a71 = cd_b2d(a57 < a22);
  a64 = arg[0][0];
  a46 = arg[11][0];
  a61 = a64 - a46;
  a61 = a61 / a22;
  a61 = cd_vfmax(a61, a57);
  a61 = cd_vfmin(a61, a14);
  a61 = cd_vif0(a71, a61);
  a71 = cd_b2d(a71 == cd_splat(0.0));
  a64 = cd_b2d(a64 < a46);
  a64 = cd_b2d(a64 == cd_splat(0.0));
  a64 = cd_vif0(a64, a14);
  a71 = cd_vif0(a71, a64);
  a61 = a61 + a71;
  a71 = arg[11][6];
  a71 = a71 - a51;
  a71 = a61 * a71;
  a51 = a51 + a71;
  a71 = arg[9][4];
  a64 = a53 / a13;
  a46 = a49 / a13;
  a64 = a64 - a46;
  a22 = a58 / a13;
  a22 = a22 - a46;
  a50 = a54 - a50;
  a46 = a50 * a50;
  a73 = a58 - a53;
  a74 = a73 * a73;
  a46 = a46 + a74;
  a46 = cd_vsqrt(a46);
  a50 = a50 / a46;
  a74 = a22 * a50;
  a75 = a64 * a50;
  a73 = a73 / a46;
  a46 = a10 * a73;
  a75 = a75 + a46;
  a74 = a74 - a75;
  a13 = a54 / a13;
  a24 = a24 - a13;
  a13 = a24 * a73;
  a74 = a74 + a13;
  a13 = a50 * a50;
  a75 = a73 * a73;
  a46 = a13 + a75;
  a46 = a46 + a13;
  a46 = a46 + a75;
  a74 = a74 / a46;
  a75 = a74 * a50;
  a13 = a64 + a75;
  a76 = a64 * a64;
  a77 = a10 * a10;
  a76 = a76 + a77;
  a77 = a76 + a14;
  a78 = a22 * a22;
  a77 = a77 + a78;
  a79 = a24 * a24;
  a77 = a77 + a79;
  a80 = a74 * a74;
  a80 = a80 * a46;
  a77 = a77 - a80;
  a81 = a13 / a77;
  a76 = a76 + a78;
  a76 = a76 + a79;
  a79 = a76 - a80;
  a79 = a79 / a77;
  a13 = a79 * a13;
  a13 = a13 - a75;
  a13 = a64 - a13;
  a76 = a76 + a14;
  a14 = a79 * a79;
  a14 = a14 * a77;
  a80 = a80 + a14;
  a76 = a76 - a80;
  a13 = a13 / a76;
  a80 = a79 * a13;
  a81 = a81 - a80;
  a80 = arg[5][0];
  a14 = a81 * a80;
  a78 = a74 * a73;
  a82 = a10 + a78;
  a83 = a82 / a77;
  a82 = a79 * a82;
  a82 = a82 - a78;
  a82 = a10 - a82;
  a82 = a82 / a76;
  a84 = a79 * a82;
  a83 = a83 - a84;
  a84 = arg[5][1];
  a85 = a83 * a84;
  a14 = a14 + a85;
  a85 = cd_splat(1.0) / a77;
  a86 = a79 / a76;
  a87 = a79 * a86;
  a85 = a85 + a87;
  a87 = arg[5][2];
  a88 = a85 * a87;
  a14 = a14 + a88;
  a88 = a22 - a75;
  a89 = a88 / a77;
  a88 = a79 * a88;
  a75 = a75 + a88;
  a75 = a22 - a75;
  a75 = a75 / a76;
  a88 = a79 * a75;
  a89 = a89 - a88;
  a88 = arg[5][3];
  a90 = a89 * a88;
  a14 = a14 + a90;
  a90 = a24 - a78;
  a77 = a90 / a77;
  a90 = a79 * a90;
  a78 = a78 + a90;
  a78 = a24 - a78;
  a78 = a78 / a76;
  a79 = a79 * a78;
  a77 = a77 - a79;
  a79 = arg[5][4];
  a90 = a77 * a79;
  a14 = a14 + a90;
  a90 = arg[5][5];
  a91 = a86 * a90;
  a14 = a14 - a91;
  a91 = a51 - a14;
  a92 = a71 * a91;
  a92 = a51 + a92;
  a93 = arg[9][5];
  a94 = arg[7][1];
  a95 = arg[1][0];
  a91 = a91 * a95;
  a91 = a94 + a91;
  a96 = a93 * a91;
  a92 = a92 + a96;
  a96 = a10 * a92;
  a97 = arg[11][2];
  a98 = arg[11][5];
  a98 = a98 - a97;
  a98 = a61 * a98;
  a97 = a97 + a98;
  a98 = a50 / a46;
  a89 = a74 * a89;
  a99 = a74 * a75;
  a89 = a89 + a99;
  a89 = a98 - a89;
  a89 = a89 * a88;
  a81 = a74 * a81;
  a99 = a74 * a13;
  a81 = a81 + a99;
  a98 = a98 + a81;
  a98 = a98 * a80;
  a46 = a73 / a46;
  a83 = a74 * a83;
  a81 = a74 * a82;
  a83 = a83 + a81;
  a83 = a46 + a83;
  a83 = a83 * a84;
  a98 = a98 + a83;
  a85 = a74 * a85;
  a83 = a74 * a86;
  a85 = a85 - a83;
  a85 = a85 * a87;
  a98 = a98 + a85;
  a89 = a89 - a98;
  a77 = a74 * a77;
  a98 = a74 * a78;
  a77 = a77 + a98;
  a46 = a46 - a77;
  a46 = a46 * a79;
  a89 = a89 + a46;
  a74 = a74 / a76;
  a74 = a74 - a83;
  a74 = a74 * a90;
  a89 = a89 - a74;
  a74 = a97 - a89;
  a83 = a71 * a74;
  a83 = a97 + a83;
  a46 = arg[7][0];
  a74 = a74 * a95;
  a74 = a46 + a74;
  a77 = a93 * a74;
  a83 = a83 + a77;
  a73 = a73 * a83;
  a96 = a96 - a73;
  a77 = arg[11][4];
  a98 = arg[11][7];
  a98 = a98 - a77;
  a61 = a61 * a98;
  a77 = a77 + a61;
  a13 = a13 * a80;
  a82 = a82 * a84;
  a13 = a13 + a82;
  a86 = a86 * a87;
  a13 = a13 - a86;
  a75 = a75 * a88;
  a13 = a13 + a75;
  a78 = a78 * a79;
  a13 = a13 + a78;
  a90 = a90 / a76;
  a13 = a13 + a90;
  a90 = a77 - a13;
  a71 = a71 * a90;
  a71 = a77 + a71;
  a76 = arg[7][2];
  a90 = a90 * a95;
  a90 = a76 + a90;
  a93 = a93 * a90;
  a71 = a71 + a93;
  a10 = a10 * a71;
  a96 = a96 + a10;
  a29 = a29 + a96;
  a26 = a26 * a29;
  a96 = a49 * a32;
  a48 = a48 + a96;
  a96 = a53 * a32;
  a96 = a48 - a96;
  a96 = a96 * a68;
  a10 = a53 * a69;
  a49 = a49 * a69;
  a10 = a10 - a49;
  a10 = a10 * a72;
  a96 = a96 + a10;
  a53 = a53 / a20;
  a53 = a32 - a53;
  a53 = a53 * a60;
  a96 = a96 + a53;
  a53 = a64 * a92;
  a50 = a50 * a83;
  a53 = a53 - a50;
  a64 = a64 * a71;
  a53 = a53 + a64;
  a96 = a96 + a53;
  a0 = a0 * a96;
  a26 = a26 - a0;
  a0 = a32 * a68;
  a53 = a69 * a72;
  a0 = a0 - a53;
  a53 = a60 / a20;
  a0 = a0 + a53;
  a53 = a0 + a92;
  a26 = a26 + a53;
  a5 = a5 + a26;
  res[0][0] = a5;
  a6 = a17 * a6;
  a3 = a18 * a3;
  a6 = a6 - a3;
  a3 = a30 * a19;
  a5 = a28 * a16;
  a3 = a3 - a5;
  a6 = a6 + a3;
  a3 = arg[8][23];
  a3 = a3 * a23;
  a6 = a6 + a3;
  a15 = a15 * a38;
  a18 = a18 * a18;
  a17 = a17 * a17;
  a18 = a18 + a17;
  a21 = a21 * a18;
  a21 = a21 + a1;
  a1 = a28 * a28;
  a18 = a30 * a30;
  a1 = a1 + a18;
  a1 = a33 * a1;
  a21 = a21 + a1;
  a21 = a21 + a4;
  a1 = arg[8][26];
  a21 = a21 + a1;
  a21 = a21 * a11;
  a15 = a15 + a21;
  a28 = a28 * a31;
  a30 = a30 * a25;
  a28 = a28 + a30;
  a28 = a33 * a28;
  a28 = a28 + a4;
  a30 = a28 * a41;
  a15 = a15 + a30;
  a6 = a6 - a15;
  a37 = a37 * a29;
  a27 = a27 * a96;
  a37 = a37 - a27;
  a37 = a37 + a53;
  a6 = a6 + a37;
  res[0][1] = a6;
  a19 = a25 * a19;
  a16 = a31 * a16;
  a19 = a19 - a16;
  a16 = arg[8][24];
  a16 = a16 * a34;
  a19 = a19 + a16;
  a36 = a36 * a38;
  a28 = a28 * a11;
  a36 = a36 + a28;
  a31 = a31 * a31;
  a25 = a25 * a25;
  a31 = a31 + a25;
  a33 = a33 * a31;
  a33 = a33 + a4;
  a4 = arg[8][27];
  a33 = a33 + a4;
  a33 = a33 * a41;
  a36 = a36 + a33;
  a19 = a19 - a36;
  a9 = a9 * a29;
  a39 = a39 * a96;
  a9 = a9 - a39;
  a9 = a9 + a53;
  a19 = a19 + a9;
  res[0][2] = a19;
  a19 = arg[8][32];
  a9 = arg[8][42];
  a53 = arg[2][3];
  a39 = cd_vsin(a53);
  a96 = a9 * a39;
  a96 = a19 + a96;
  a29 = arg[8][43];
  a36 = cd_vcos(a53);
  a33 = a29 * a36;
  a96 = a96 + a33;
  a96 = a96 - a19;
  a33 = arg[8][36];
  a41 = arg[3][3];
  a4 = a41 * a41;
  a31 = arg[8][31];
  a9 = a9 * a36;
  a9 = a31 + a9;
  a29 = a29 * a39;
  a9 = a9 - a29;
  a9 = a9 - a31;
  a29 = a4 * a9;
  a29 = a8 + a29;
  a29 = a33 * a29;
  a29 = a96 * a29;
  a25 = a4 * a96;
  a25 = a12 + a25;
  a25 = a33 * a25;
  a25 = a9 * a25;
  a29 = a29 - a25;
  a25 = arg[8][33];
  a28 = a25 * a39;
  a28 = a19 + a28;
  a11 = arg[8][44];
  a38 = arg[2][4];
  a53 = a53 + a38;
  a38 = cd_vsin(a53);
  a16 = a11 * a38;
  a16 = a28 + a16;
  a34 = arg[8][45];
  a6 = cd_vcos(a53);
  a37 = a34 * a6;
  a16 = a16 + a37;
  a37 = a16 - a19;
  a27 = arg[8][37];
  a4 = a4 * a25;
  a15 = a4 * a36;
  a15 = a8 + a15;
  a30 = arg[3][4];
  a21 = a41 + a30;
  a1 = a21 * a21;
  a25 = a25 * a36;
  a25 = a31 + a25;
  a11 = a11 * a6;
  a11 = a25 + a11;
  a34 = a34 * a38;
  a11 = a11 - a34;
  a34 = a11 - a25;
  a36 = a1 * a34;
  a36 = a15 + a36;
  a36 = a27 * a36;
  a18 = a37 * a36;
  a11 = a11 - a31;
  a4 = a4 * a39;
  a4 = a12 + a4;
  a16 = a16 - a28;
  a39 = a1 * a16;
  a39 = a4 + a39;
  a39 = a27 * a39;
  a17 = a11 * a39;
  a18 = a18 - a17;
  a29 = a29 + a18;
  a18 = arg[8][34];
  a17 = a18 * a38;
  a17 = a28 + a17;
  a3 = arg[8][46];
  a23 = arg[2][5];
  a53 = a53 + a23;
  a23 = cd_vsin(a53);
  a5 = a3 * a23;
  a5 = a17 + a5;
  a26 = arg[8][47];
  a53 = cd_vcos(a53);
  a64 = a26 * a53;
  a5 = a5 + a64;
  a64 = a5 - a19;
  a83 = arg[8][38];
  a1 = a1 * a18;
  a10 = a1 * a6;
  a15 = a15 + a10;
  a10 = arg[3][5];
  a21 = a21 + a10;
  a21 = a21 * a21;
  a18 = a18 * a6;
  a18 = a25 + a18;
  a3 = a3 * a53;
  a3 = a18 + a3;
  a26 = a26 * a23;
  a3 = a3 - a26;
  a26 = a3 - a18;
  a6 = a21 * a26;
  a6 = a15 + a6;
  a6 = a83 * a6;
  a93 = a64 * a6;
  a95 = a3 - a31;
  a1 = a1 * a38;
  a4 = a4 + a1;
  a1 = a5 - a17;
  a38 = a21 * a1;
  a38 = a4 + a38;
  a38 = a83 * a38;
  a78 = a95 * a38;
  a93 = a93 - a78;
  a29 = a29 + a93;
  a93 = arg[8][53];
  a93 = a93 * a41;
  a29 = a29 + a93;
  a9 = a9 * a9;
  a96 = a96 * a96;
  a9 = a9 + a96;
  a33 = a33 * a9;
  a9 = arg[8][39];
  a33 = a33 + a9;
  a9 = a11 * a11;
  a96 = a37 * a37;
  a9 = a9 + a96;
  a9 = a27 * a9;
  a33 = a33 + a9;
  a9 = arg[8][40];
  a33 = a33 + a9;
  a96 = a95 * a95;
  a93 = a64 * a64;
  a96 = a96 + a93;
  a96 = a83 * a96;
  a33 = a33 + a96;
  a96 = arg[8][41];
  a33 = a33 + a96;
  a93 = arg[8][56];
  a33 = a33 + a93;
  a93 = arg[8][35];
  a41 = a93 * a53;
  a18 = a18 + a41;
  a78 = a18 - a25;
  a79 = a78 - a41;
  a75 = a93 * a23;
  a17 = a17 + a75;
  a19 = a17 - a19;
  a88 = a19 * a79;
  a17 = a17 - a28;
  a18 = a18 - a31;
  a31 = a41 - a18;
  a86 = a17 * a31;
  a88 = a88 + a86;
  a86 = a18 - a78;
  a87 = a75 * a86;
  a88 = a88 + a87;
  a79 = a79 / a88;
  a87 = a58 * a59;
  a45 = a45 - a87;
  a87 = a63 * a54;
  a45 = a45 - a87;
  a21 = a21 * a93;
  a53 = a21 * a53;
  a15 = a15 + a53;
  a8 = a8 - a15;
  a45 = a45 - a8;
  a79 = a79 * a45;
  a8 = a17 - a75;
  a8 = a8 / a88;
  a15 = a54 * a59;
  a43 = a43 + a15;
  a63 = a63 * a58;
  a43 = a43 - a63;
  a21 = a21 * a23;
  a4 = a4 + a21;
  a12 = a12 - a4;
  a43 = a43 - a12;
  a8 = a8 * a43;
  a79 = a79 + a8;
  a8 = a75 * a78;
  a12 = a17 * a41;
  a8 = a8 - a12;
  a8 = a8 / a88;
  a8 = a8 * a59;
  a79 = a79 + a8;
  a33 = a33 * a79;
  a11 = a11 * a34;
  a37 = a37 * a16;
  a11 = a11 + a37;
  a11 = a27 * a11;
  a11 = a11 + a9;
  a3 = a3 - a25;
  a25 = a95 * a3;
  a5 = a5 - a28;
  a28 = a64 * a5;
  a25 = a25 + a28;
  a25 = a83 * a25;
  a11 = a11 + a25;
  a11 = a11 + a96;
  a31 = a31 / a88;
  a31 = a31 * a45;
  a25 = a75 - a19;
  a25 = a25 / a88;
  a25 = a25 * a43;
  a31 = a31 + a25;
  a25 = a19 * a41;
  a28 = a75 * a18;
  a25 = a25 - a28;
  a25 = a25 / a88;
  a25 = a25 * a59;
  a31 = a31 + a25;
  a25 = a11 * a31;
  a33 = a33 + a25;
  a95 = a95 * a26;
  a64 = a64 * a1;
  a95 = a95 + a64;
  a95 = a83 * a95;
  a95 = a95 + a96;
  a86 = a86 / a88;
  a86 = a86 * a45;
  a45 = a19 - a17;
  a45 = a45 / a88;
  a45 = a45 * a43;
  a86 = a86 + a45;
  a45 = a17 * a18;
  a43 = a19 * a78;
  a45 = a45 - a43;
  a45 = a45 / a88;
  a45 = a45 * a59;
  a86 = a86 + a45;
  a45 = a95 * a86;
  a33 = a33 + a45;
  a29 = a29 - a33;
  a33 = a54 * a32;
  a33 = a33 - a67;
  a33 = a33 * a68;
  a67 = a54 * a69;
  a70 = a70 - a67;
  a70 = a70 * a72;
  a33 = a33 + a70;
  a54 = a54 / a20;
  a54 = a54 - a69;
  a54 = a54 * a60;
  a33 = a33 + a54;
  a54 = a24 * a92;
  a73 = a73 + a54;
  a24 = a24 * a71;
  a73 = a73 + a24;
  a33 = a33 + a73;
  a18 = a18 * a33;
  a73 = a58 * a32;
  a48 = a48 - a73;
  a48 = a48 * a68;
  a69 = a58 * a69;
  a69 = a69 - a49;
  a69 = a69 * a72;
  a48 = a48 + a69;
  a58 = a58 / a20;
  a32 = a32 - a58;
  a32 = a32 * a60;
  a48 = a48 + a32;
  a92 = a22 * a92;
  a50 = a50 + a92;
  a22 = a22 * a71;
  a50 = a50 + a22;
  a48 = a48 + a50;
  a19 = a19 * a48;
  a18 = a18 - a19;
  a0 = a0 + a71;
  a18 = a18 + a0;
  a29 = a29 + a18;
  res[0][3] = a29;
  a36 = a16 * a36;
  a39 = a34 * a39;
  a36 = a36 - a39;
  a39 = a5 * a6;
  a29 = a3 * a38;
  a39 = a39 - a29;
  a36 = a36 + a39;
  a39 = arg[8][54];
  a39 = a39 * a30;
  a36 = a36 + a39;
  a11 = a11 * a79;
  a34 = a34 * a34;
  a16 = a16 * a16;
  a34 = a34 + a16;
  a27 = a27 * a34;
  a27 = a27 + a9;
  a9 = a3 * a3;
  a34 = a5 * a5;
  a9 = a9 + a34;
  a9 = a83 * a9;
  a27 = a27 + a9;
  a27 = a27 + a96;
  a9 = arg[8][57];
  a27 = a27 + a9;
  a27 = a27 * a31;
  a11 = a11 + a27;
  a3 = a3 * a26;
  a5 = a5 * a1;
  a3 = a3 + a5;
  a3 = a83 * a3;
  a3 = a3 + a96;
  a5 = a3 * a86;
  a11 = a11 + a5;
  a36 = a36 - a11;
  a78 = a78 * a33;
  a17 = a17 * a48;
  a78 = a78 - a17;
  a78 = a78 + a0;
  a36 = a36 + a78;
  res[0][4] = a36;
  a6 = a1 * a6;
  a38 = a26 * a38;
  a6 = a6 - a38;
  a38 = arg[8][55];
  a38 = a38 * a10;
  a6 = a6 + a38;
  a95 = a95 * a79;
  a3 = a3 * a31;
  a95 = a95 + a3;
  a26 = a26 * a26;
  a1 = a1 * a1;
  a26 = a26 + a1;
  a83 = a83 * a26;
  a83 = a83 + a96;
  a96 = arg[8][58];
  a83 = a83 + a96;
  a83 = a83 * a86;
  a95 = a95 + a83;
  a6 = a6 - a95;
  a41 = a41 * a33;
  a75 = a75 * a48;
  a41 = a41 - a75;
  a41 = a41 + a0;
  a6 = a6 + a41;
  res[0][5] = a6;
  a6 = arg[6][0];
  a6 = cd_b2d(a6 != a57);
  a74 = cd_vif0(a6, a74);
  a57 = cd_b2d(a6 == cd_splat(0.0));
  a46 = cd_vif0(a57, a46);
  a74 = a74 + a46;
  res[1][0] = a74;
  a91 = cd_vif0(a6, a91);
  a94 = cd_vif0(a57, a94);
  a91 = a91 + a94;
  res[1][1] = a91;
  a90 = cd_vif0(a6, a90);
  a76 = cd_vif0(a57, a76);
  a90 = a90 + a76;
  res[1][2] = a90;
  a90 = cd_vcos(a65);
  a76 = a90 * a52;
  a91 = cd_vsin(a65);
  a94 = a91 * a55;
  a76 = a76 - a94;
  a76 = a47 + a76;
  res[2][0] = a76;
  a52 = a91 * a52;
  a55 = a90 * a55;
  a52 = a52 + a55;
  a52 = a66 + a52;
  res[2][1] = a52;
  a52 = a90 * a7;
  a55 = a91 * a40;
  a52 = a52 - a55;
  a52 = a47 + a52;
  res[2][2] = a52;
  a91 = a91 * a7;
  a90 = a90 * a40;
  a91 = a91 + a90;
  a91 = a66 + a91;
  res[2][3] = a91;
  res[3][0] = a97;
  res[3][1] = a51;
  res[3][2] = a77;
  a89 = cd_vif0(a6, a89);
  a77 = cd_splat(NAN);
  a57 = cd_vif0(a57, a77);
  a89 = a89 + a57;
  res[4][0] = a89;
  a14 = cd_vif0(a6, a14);
  a14 = a14 + a57;
  res[4][1] = a14;
  a6 = cd_vif0(a6, a13);
  a6 = a6 + a57;
  res[4][2] = a6;
  res[5][0] = a47;
  res[5][1] = a66;
  res[5][2] = a65;
  res[5][3] = a44;
  res[5][4] = a35;
  res[5][5] = a62;
  res[5][6] = a42;
  res[5][7] = a2;
  res[5][8] = a56;
}

CASADI_SYMBOL_EXPORT int two_arm_weld_law_oic_lanes(void) { return CD_LANES; }
