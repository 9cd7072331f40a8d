/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'oic' (oic.py, sha256 3979989b0f79f577) for system 'three_arm'. SIMD lanes.
 * inputs hash 318579421aedaaad; regenerated from derive/ and the law file. */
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

void three_arm_law_oic_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99;
  a0 = arg[8][6];
  a1 = arg[8][8];
  a2 = a1 * a1;
  a3 = arg[8][4];
  a4 = arg[2][0];
  a5 = cd_vcos(a4);
  a6 = a5 * a5;
  a7 = a3 * a6;
  a8 = a2 * a7;
  a0 = a0 + a8;
  a8 = arg[8][9];
  a9 = a8 * a8;
  a7 = a7 * a9;
  a0 = a0 + a7;
  a7 = cd_vsin(a4);
  a10 = a7 * a7;
  a11 = a3 * a10;
  a2 = a2 * a11;
  a0 = a0 + a2;
  a9 = a9 * a11;
  a0 = a0 + a9;
  a9 = arg[8][2];
  a11 = a9 * a9;
  a2 = arg[8][5];
  a11 = a11 * a2;
  a6 = a6 * a11;
  a0 = a0 + a6;
  a10 = a10 * a11;
  a0 = a0 + a10;
  a10 = a5 * a9;
  a11 = arg[8][11];
  a6 = arg[2][1];
  a4 = a4 + a6;
  a6 = cd_vsin(a4);
  a12 = a2 * a6;
  a13 = a11 * a12;
  a14 = a10 * a13;
  a15 = cd_splat(2.0) * a14;
  a0 = a0 - a15;
  a15 = arg[8][10];
  a4 = cd_vcos(a4);
  a16 = a4 * a2;
  a17 = a15 * a16;
  a18 = a10 * a17;
  a19 = cd_splat(2.0) * a18;
  a0 = a0 + a19;
  a19 = a9 * a7;
  a16 = a11 * a16;
  a20 = a19 * a16;
  a21 = cd_splat(2.0) * a20;
  a0 = a0 + a21;
  a12 = a15 * a12;
  a21 = a19 * a12;
  a22 = cd_splat(2.0) * a21;
  a0 = a0 + a22;
  a22 = arg[8][7];
  a23 = a15 * a15;
  a24 = a4 * a4;
  a24 = a24 * a2;
  a25 = a23 * a24;
  a22 = a22 + a25;
  a25 = a11 * a11;
  a24 = a24 * a25;
  a22 = a22 + a24;
  a24 = a6 * a6;
  a24 = a2 * a24;
  a23 = a23 * a24;
  a22 = a22 + a23;
  a25 = a25 * a24;
  a22 = a22 + a25;
  a0 = a0 + a22;
  a25 = arg[8][19];
  a0 = a0 + a25;
  a25 = arg[8][3];
  a24 = a4 * a25;
  a25 = a25 * a6;
  a23 = a10 + a24;
  a26 = a25 * a23;
  a27 = a19 + a25;
  a28 = a27 * a24;
  a26 = a26 - a28;
  a28 = a24 / a26;
  a29 = arg[10][6];
  a30 = arg[9][2];
  a31 = arg[10][3];
  a32 = arg[3][6];
  a31 = a31 - a32;
  a31 = a30 * a31;
  a32 = arg[9][1];
  a33 = arg[10][0];
  a34 = arg[2][6];
  a34 = a33 - a34;
  a34 = a32 * a34;
  a31 = a31 + a34;
  a34 = arg[4][0];
  a31 = a31 + a34;
  a35 = arg[9][0];
  a31 = a31 / a35;
  a29 = a29 + a31;
  a31 = arg[2][8];
  a36 = cd_vsin(a31);
  a37 = arg[8][12];
  a38 = a36 * a37;
  a39 = cd_vcos(a31);
  a40 = arg[8][13];
  a41 = a39 * a40;
  a38 = a38 + a41;
  a41 = arg[10][8];
  a42 = cd_splat(0.0);
  a43 = arg[9][3];
  a44 = cd_b2d(a42 < a43);
  a43 = cd_vif0(a44, a43);
  a44 = cd_b2d(a44 == cd_splat(0.0));
  a45 = arg[8][64];
  a46 = arg[8][63];
  a47 = a45 / a46;
  a47 = cd_vsqrt(a47);
  a44 = cd_vif0(a44, a47);
  a43 = a43 + a44;
  a43 = a43 * a43;
  a44 = a30 * a43;
  a47 = arg[10][5];
  a48 = arg[3][8];
  a47 = a47 - a48;
  a44 = a44 * a47;
  a47 = a32 * a43;
  a49 = arg[10][2];
  a31 = a49 - a31;
  a47 = a47 * a31;
  a44 = a44 + a47;
  a47 = arg[4][2];
  a44 = a44 + a47;
  a43 = a35 * a43;
  a44 = a44 / a43;
  a41 = a41 + a44;
  a44 = a38 * a41;
  a44 = a29 - a44;
  a48 = a48 * a48;
  a43 = a39 * a37;
  a31 = a36 * a40;
  a43 = a43 - a31;
  a31 = a48 * a43;
  a44 = a44 - a31;
  a31 = arg[3][0];
  a50 = arg[3][1];
  a51 = a31 * a50;
  a51 = cd_splat(2.0) * a51;
  a52 = a24 * a51;
  a53 = a31 * a31;
  a54 = a24 * a53;
  a52 = a52 + a54;
  a54 = a50 * a50;
  a55 = a24 * a54;
  a52 = a52 + a55;
  a55 = a10 * a53;
  a52 = a52 + a55;
  a44 = a44 + a52;
  a28 = a28 * a44;
  a52 = a25 / a26;
  a56 = arg[10][7];
  a57 = arg[10][4];
  a58 = arg[3][7];
  a57 = a57 - a58;
  a30 = a30 * a57;
  a57 = arg[10][1];
  a58 = arg[2][7];
  a58 = a57 - a58;
  a32 = a32 * a58;
  a30 = a30 + a32;
  a32 = arg[4][1];
  a30 = a30 + a32;
  a30 = a30 / a35;
  a56 = a56 + a30;
  a30 = a43 * a41;
  a30 = a56 + a30;
  a35 = a48 * a38;
  a30 = a30 - a35;
  a35 = a51 * a25;
  a58 = a19 * a53;
  a35 = a35 + a58;
  a53 = a25 * a53;
  a35 = a35 + a53;
  a53 = a25 * a54;
  a35 = a35 + a53;
  a30 = a30 + a35;
  a52 = a52 * a30;
  a28 = a28 + a52;
  a0 = a0 * a28;
  a18 = a18 - a14;
  a18 = a18 + a20;
  a18 = a18 + a21;
  a18 = a18 + a22;
  a21 = a23 / a26;
  a21 = a21 * a44;
  a26 = a27 / a26;
  a26 = a26 * a30;
  a21 = a21 + a26;
  a26 = a18 * a21;
  a0 = a0 - a26;
  a26 = a5 * a8;
  a30 = arg[8][65];
  a26 = a26 * a30;
  a26 = a26 * a3;
  a44 = arg[8][66];
  a20 = a44 * a3;
  a20 = a1 * a20;
  a5 = a5 * a20;
  a26 = a26 - a5;
  a5 = cd_splat(2.0) * a4;
  a5 = a5 * a15;
  a5 = a5 * a9;
  a5 = a5 * a2;
  a5 = a5 * a7;
  a5 = a5 * a31;
  a5 = a5 * a50;
  a26 = a26 + a5;
  a5 = a4 * a15;
  a5 = a5 * a9;
  a5 = a5 * a2;
  a5 = a5 * a7;
  a5 = a5 * a54;
  a26 = a26 + a5;
  a5 = a4 * a11;
  a20 = a5 * a30;
  a20 = a20 * a2;
  a26 = a26 + a20;
  a1 = a1 * a30;
  a1 = a1 * a3;
  a1 = a1 * a7;
  a26 = a26 + a1;
  a8 = a8 * a44;
  a8 = a8 * a3;
  a8 = a8 * a7;
  a26 = a26 + a8;
  a8 = a15 * a30;
  a8 = a8 * a2;
  a8 = a8 * a6;
  a26 = a26 + a8;
  a8 = a11 * a44;
  a8 = a8 * a2;
  a8 = a8 * a6;
  a26 = a26 + a8;
  a9 = a30 * a9;
  a9 = a9 * a2;
  a9 = a9 * a7;
  a26 = a26 + a9;
  a9 = a44 * a2;
  a7 = a10 * a9;
  a26 = a26 - a7;
  a7 = a51 * a13;
  a7 = a7 * a19;
  a26 = a26 - a7;
  a19 = a13 * a19;
  a19 = a19 * a54;
  a26 = a26 - a19;
  a54 = a10 * a54;
  a19 = a16 * a54;
  a26 = a26 - a19;
  a10 = a10 * a51;
  a51 = a16 * a10;
  a26 = a26 - a51;
  a54 = a12 * a54;
  a26 = a26 - a54;
  a10 = a12 * a10;
  a26 = a26 - a10;
  a10 = a15 * a9;
  a4 = a4 * a10;
  a26 = a26 - a4;
  a10 = arg[8][17];
  a10 = a10 * a31;
  a26 = a26 + a10;
  a0 = a0 + a26;
  a26 = arg[8][33];
  a10 = a36 * a26;
  a31 = arg[8][34];
  a54 = a39 * a31;
  a10 = a10 + a54;
  a54 = a38 + a10;
  a51 = arg[8][54];
  a19 = a36 * a51;
  a7 = arg[8][55];
  a8 = a39 * a7;
  a19 = a19 + a8;
  a54 = a54 + a19;
  a8 = cd_splat(3.0);
  a54 = a54 / a8;
  a3 = a38 * a38;
  a1 = a43 * a43;
  a3 = a3 + a1;
  a1 = a10 * a10;
  a3 = a3 + a1;
  a1 = a39 * a26;
  a20 = a36 * a31;
  a1 = a1 - a20;
  a20 = a1 * a1;
  a3 = a3 + a20;
  a20 = a19 * a19;
  a3 = a3 + a20;
  a39 = a39 * a51;
  a36 = a36 * a7;
  a39 = a39 - a36;
  a36 = a39 * a39;
  a3 = a3 + a36;
  a36 = a54 * a54;
  a36 = a8 * a36;
  a20 = a43 + a1;
  a20 = a20 + a39;
  a20 = a20 / a8;
  a14 = a20 * a20;
  a8 = a8 * a14;
  a36 = a36 + a8;
  a3 = a3 - a36;
  a36 = a54 / a3;
  a8 = a43 * a36;
  a14 = a20 * a36;
  a8 = a8 - a14;
  a52 = a46 * a29;
  a35 = a46 * a30;
  a52 = a52 - a35;
  a52 = a52 - a34;
  a8 = a8 * a52;
  a34 = cd_splat(0.3333333333333333);
  a35 = a20 / a3;
  a20 = a20 * a35;
  a20 = a34 + a20;
  a53 = a43 * a35;
  a53 = a20 - a53;
  a59 = a46 * a56;
  a46 = a46 * a44;
  a59 = a59 - a46;
  a59 = a59 - a32;
  a53 = a53 * a59;
  a8 = a8 + a53;
  a53 = a43 / a3;
  a53 = a53 - a35;
  a45 = a45 * a41;
  a45 = a45 - a47;
  a53 = a53 * a45;
  a8 = a8 + a53;
  a53 = a10 - a38;
  a47 = a1 - a43;
  a32 = a47 * a47;
  a46 = a53 * a53;
  a32 = a32 + a46;
  a32 = cd_vsqrt(a32);
  a53 = a53 / a32;
  a46 = arg[11][2];
  a60 = arg[11][1];
  a61 = cd_b2d(a42 < a60);
  a62 = arg[0][0];
  a63 = arg[11][0];
  a64 = a62 - a63;
  a64 = a64 / a60;
  a64 = cd_vfmax(a64, a42);
  a60 = cd_splat(1.0);
  a64 = cd_vfmin(a64, a60);
  a64 = cd_vif0(a61, a64);
  a61 = cd_b2d(a61 == cd_splat(0.0));
  a62 = cd_b2d(a62 < a63);
  a62 = cd_b2d(a62 == cd_splat(0.0));
  a62 = cd_vif0(a62, a60);
  a61 = cd_vif0(a61, a62);
  a64 = a64 + a61;
  a61 = arg[11][5];
  a61 = a61 - a46;
  a61 = a64 * a61;
  a46 = a46 + a61;
  a61 = arg[9][4];
  a47 = a47 / a32;
  a32 = a47 * a47;
  a62 = a53 * a53;
  a60 = a32 + a62;
  a60 = a60 + a32;
  a60 = a60 + a62;
  a62 = a47 / a60;
  a43 = a39 - a43;
  a32 = a43 * a43;
  a63 = a19 - a38;
  a65 = a63 * a63;
  a32 = a32 + a65;
  a32 = cd_vsqrt(a32);
  a43 = a43 / a32;
  a65 = a43 * a47;
  a63 = a63 / a32;
  a32 = a63 * a53;
  a65 = a65 + a32;
  a65 = a65 / a60;
  a32 = a65 * a47;
  a66 = a43 * a43;
  a67 = a63 * a63;
  a68 = a66 + a67;
  a68 = a68 + a66;
  a68 = a68 + a67;
  a67 = a65 * a65;
  a67 = a67 * a60;
  a68 = a68 - a67;
  a67 = a32 / a68;
  a66 = a39 - a1;
  a69 = a66 * a66;
  a70 = a19 - a10;
  a71 = a70 * a70;
  a69 = a69 + a71;
  a69 = cd_vsqrt(a69);
  a66 = a66 / a69;
  a71 = a66 * a43;
  a70 = a70 / a69;
  a69 = a70 * a63;
  a71 = a71 + a69;
  a69 = a66 * a47;
  a72 = a70 * a53;
  a69 = a69 + a72;
  a69 = a69 / a60;
  a72 = a69 * a65;
  a72 = a72 * a60;
  a71 = a71 + a72;
  a71 = a71 / a68;
  a72 = a69 * a47;
  a73 = a71 * a32;
  a73 = a72 + a73;
  a73 = a73 - a66;
  a74 = a66 * a66;
  a75 = a70 * a70;
  a76 = a74 + a75;
  a76 = a76 + a74;
  a76 = a76 + a75;
  a75 = a69 * a69;
  a75 = a75 * a60;
  a74 = a71 * a71;
  a74 = a74 * a68;
  a75 = a75 + a74;
  a76 = a76 - a75;
  a73 = a73 / a76;
  a75 = a71 * a73;
  a67 = a67 + a75;
  a75 = a65 * a67;
  a74 = a69 * a73;
  a75 = a75 + a74;
  a75 = a62 + a75;
  a74 = arg[5][2];
  a75 = a75 * a74;
  a32 = a32 - a43;
  a77 = a32 / a68;
  a32 = a71 * a32;
  a72 = a72 + a32;
  a72 = a72 / a76;
  a32 = a71 * a72;
  a77 = a77 + a32;
  a32 = a65 * a77;
  a78 = a69 * a72;
  a32 = a32 + a78;
  a62 = a62 + a32;
  a32 = arg[5][0];
  a62 = a62 * a32;
  a60 = a53 / a60;
  a78 = a65 * a53;
  a79 = a78 - a63;
  a80 = a79 / a68;
  a81 = a69 * a53;
  a79 = a71 * a79;
  a79 = a81 + a79;
  a79 = a79 / a76;
  a82 = a71 * a79;
  a80 = a80 + a82;
  a82 = a65 * a80;
  a83 = a69 * a79;
  a82 = a82 + a83;
  a82 = a60 + a82;
  a83 = arg[5][1];
  a82 = a82 * a83;
  a62 = a62 + a82;
  a75 = a75 - a62;
  a62 = a78 / a68;
  a78 = a71 * a78;
  a81 = a81 + a78;
  a81 = a81 - a70;
  a81 = a81 / a76;
  a78 = a71 * a81;
  a62 = a62 + a78;
  a78 = a65 * a62;
  a82 = a69 * a81;
  a78 = a78 + a82;
  a60 = a60 + a78;
  a78 = arg[5][3];
  a60 = a60 * a78;
  a75 = a75 + a60;
  a60 = a43 / a68;
  a82 = a71 * a43;
  a82 = a66 - a82;
  a82 = a82 / a76;
  a84 = a71 * a82;
  a60 = a60 - a84;
  a84 = a65 * a60;
  a85 = a69 * a82;
  a84 = a84 - a85;
  a85 = arg[5][4];
  a84 = a84 * a85;
  a75 = a75 - a84;
  a68 = a63 / a68;
  a84 = a71 * a63;
  a84 = a70 - a84;
  a84 = a84 / a76;
  a71 = a71 * a84;
  a68 = a68 - a71;
  a65 = a65 * a68;
  a69 = a69 * a84;
  a65 = a65 - a69;
  a69 = arg[5][5];
  a65 = a65 * a69;
  a75 = a75 - a65;
  a65 = a46 - a75;
  a71 = a61 * a65;
  a71 = a46 + a71;
  a76 = arg[9][5];
  a86 = arg[7][0];
  a87 = arg[1][0];
  a65 = a65 * a87;
  a65 = a86 + a65;
  a88 = a76 * a65;
  a71 = a71 + a88;
  a53 = a53 * a71;
  a88 = arg[11][3];
  a89 = arg[11][6];
  a89 = a89 - a88;
  a89 = a64 * a89;
  a88 = a88 + a89;
  a77 = a77 * a32;
  a80 = a80 * a83;
  a77 = a77 + a80;
  a67 = a67 * a74;
  a77 = a77 - a67;
  a62 = a62 * a78;
  a77 = a77 - a62;
  a60 = a60 * a85;
  a77 = a77 + a60;
  a68 = a68 * a69;
  a77 = a77 + a68;
  a68 = a88 - a77;
  a60 = a61 * a68;
  a60 = a88 + a60;
  a62 = arg[7][1];
  a68 = a68 * a87;
  a68 = a62 + a68;
  a67 = a76 * a68;
  a60 = a60 + a67;
  a63 = a63 * a60;
  a67 = a53 + a63;
  a8 = a8 - a67;
  a23 = a23 * a8;
  a67 = a54 * a36;
  a34 = a34 + a67;
  a67 = a38 * a36;
  a67 = a34 - a67;
  a67 = a67 * a52;
  a80 = a38 * a35;
  a54 = a54 * a35;
  a80 = a80 - a54;
  a80 = a80 * a59;
  a67 = a67 + a80;
  a38 = a38 / a3;
  a38 = a36 - a38;
  a38 = a38 * a45;
  a67 = a67 + a38;
  a47 = a47 * a71;
  a43 = a43 * a60;
  a60 = a47 + a43;
  a67 = a67 - a60;
  a27 = a27 * a67;
  a23 = a23 - a27;
  a0 = a0 + a23;
  res[0][0] = a0;
  a18 = a18 * a28;
  a28 = arg[8][20];
  a22 = a22 + a28;
  a22 = a22 * a21;
  a18 = a18 - a22;
  a2 = a30 * a2;
  a5 = a5 * a2;
  a15 = a15 * a2;
  a15 = a6 * a15;
  a5 = a5 + a15;
  a11 = a11 * a9;
  a6 = a6 * a11;
  a5 = a5 + a6;
  a13 = a58 * a13;
  a5 = a5 + a13;
  a58 = a58 * a17;
  a5 = a5 - a58;
  a16 = a16 * a55;
  a5 = a5 + a16;
  a12 = a12 * a55;
  a5 = a5 + a12;
  a5 = a5 - a4;
  a4 = arg[8][18];
  a4 = a4 * a50;
  a5 = a5 + a4;
  a18 = a18 + a5;
  a24 = a24 * a8;
  a25 = a25 * a67;
  a24 = a24 - a25;
  a18 = a18 + a24;
  res[0][1] = a18;
  a18 = arg[8][27];
  a24 = arg[8][29];
  a25 = a24 * a24;
  a67 = arg[8][25];
  a8 = arg[2][2];
  a5 = cd_vcos(a8);
  a4 = a5 * a5;
  a50 = a67 * a4;
  a12 = a25 * a50;
  a18 = a18 + a12;
  a12 = arg[8][30];
  a55 = a12 * a12;
  a50 = a50 * a55;
  a18 = a18 + a50;
  a50 = cd_vsin(a8);
  a16 = a50 * a50;
  a58 = a67 * a16;
  a25 = a25 * a58;
  a18 = a18 + a25;
  a55 = a55 * a58;
  a18 = a18 + a55;
  a55 = arg[8][23];
  a58 = a55 * a55;
  a25 = arg[8][26];
  a58 = a58 * a25;
  a4 = a4 * a58;
  a18 = a18 + a4;
  a16 = a16 * a58;
  a18 = a18 + a16;
  a16 = a5 * a55;
  a58 = arg[8][32];
  a4 = arg[2][3];
  a8 = a8 + a4;
  a4 = cd_vsin(a8);
  a17 = a25 * a4;
  a13 = a58 * a17;
  a6 = a16 * a13;
  a11 = cd_splat(2.0) * a6;
  a18 = a18 - a11;
  a11 = arg[8][31];
  a8 = cd_vcos(a8);
  a9 = a8 * a25;
  a15 = a11 * a9;
  a2 = a16 * a15;
  a22 = cd_splat(2.0) * a2;
  a18 = a18 + a22;
  a22 = a55 * a50;
  a9 = a58 * a9;
  a21 = a22 * a9;
  a28 = cd_splat(2.0) * a21;
  a18 = a18 + a28;
  a17 = a11 * a17;
  a28 = a22 * a17;
  a0 = cd_splat(2.0) * a28;
  a18 = a18 + a0;
  a0 = arg[8][28];
  a23 = a11 * a11;
  a27 = a8 * a8;
  a27 = a27 * a25;
  a60 = a23 * a27;
  a0 = a0 + a60;
  a60 = a58 * a58;
  a27 = a27 * a60;
  a0 = a0 + a27;
  a27 = a4 * a4;
  a27 = a25 * a27;
  a23 = a23 * a27;
  a0 = a0 + a23;
  a60 = a60 * a27;
  a0 = a0 + a60;
  a18 = a18 + a0;
  a60 = arg[8][40];
  a18 = a18 + a60;
  a60 = arg[8][24];
  a27 = a8 * a60;
  a60 = a60 * a4;
  a23 = a16 + a27;
  a71 = a60 * a23;
  a38 = a22 + a60;
  a80 = a38 * a27;
  a71 = a71 - a80;
  a80 = a27 / a71;
  a89 = a10 * a41;
  a89 = a29 - a89;
  a90 = a48 * a1;
  a89 = a89 - a90;
  a90 = arg[3][2];
  a91 = arg[3][3];
  a92 = a90 * a91;
  a92 = cd_splat(2.0) * a92;
  a93 = a27 * a92;
  a94 = a90 * a90;
  a95 = a27 * a94;
  a93 = a93 + a95;
  a95 = a91 * a91;
  a96 = a27 * a95;
  a93 = a93 + a96;
  a96 = a16 * a94;
  a93 = a93 + a96;
  a89 = a89 + a93;
  a80 = a80 * a89;
  a93 = a60 / a71;
  a97 = a1 * a41;
  a97 = a56 + a97;
  a98 = a48 * a10;
  a97 = a97 - a98;
  a98 = a92 * a60;
  a99 = a22 * a94;
  a98 = a98 + a99;
  a94 = a60 * a94;
  a98 = a98 + a94;
  a94 = a60 * a95;
  a98 = a98 + a94;
  a97 = a97 + a98;
  a93 = a93 * a97;
  a80 = a80 + a93;
  a18 = a18 * a80;
  a2 = a2 - a6;
  a2 = a2 + a21;
  a2 = a2 + a28;
  a2 = a2 + a0;
  a28 = a23 / a71;
  a28 = a28 * a89;
  a71 = a38 / a71;
  a71 = a71 * a97;
  a28 = a28 + a71;
  a71 = a2 * a28;
  a18 = a18 - a71;
  a71 = a5 * a12;
  a71 = a71 * a30;
  a71 = a71 * a67;
  a97 = a44 * a67;
  a97 = a24 * a97;
  a5 = a5 * a97;
  a71 = a71 - a5;
  a5 = cd_splat(2.0) * a8;
  a5 = a5 * a11;
  a5 = a5 * a55;
  a5 = a5 * a25;
  a5 = a5 * a50;
  a5 = a5 * a90;
  a5 = a5 * a91;
  a71 = a71 + a5;
  a5 = a8 * a11;
  a5 = a5 * a55;
  a5 = a5 * a25;
  a5 = a5 * a50;
  a5 = a5 * a95;
  a71 = a71 + a5;
  a5 = a8 * a58;
  a97 = a5 * a30;
  a97 = a97 * a25;
  a71 = a71 + a97;
  a24 = a24 * a30;
  a24 = a24 * a67;
  a24 = a24 * a50;
  a71 = a71 + a24;
  a12 = a12 * a44;
  a12 = a12 * a67;
  a12 = a12 * a50;
  a71 = a71 + a12;
  a12 = a11 * a30;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a71 = a71 + a12;
  a12 = a58 * a44;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a71 = a71 + a12;
  a55 = a30 * a55;
  a55 = a55 * a25;
  a55 = a55 * a50;
  a71 = a71 + a55;
  a55 = a44 * a25;
  a50 = a16 * a55;
  a71 = a71 - a50;
  a50 = a92 * a13;
  a50 = a50 * a22;
  a71 = a71 - a50;
  a22 = a13 * a22;
  a22 = a22 * a95;
  a71 = a71 - a22;
  a95 = a16 * a95;
  a22 = a9 * a95;
  a71 = a71 - a22;
  a16 = a16 * a92;
  a92 = a9 * a16;
  a71 = a71 - a92;
  a95 = a17 * a95;
  a71 = a71 - a95;
  a16 = a17 * a16;
  a71 = a71 - a16;
  a16 = a11 * a55;
  a8 = a8 * a16;
  a71 = a71 - a8;
  a16 = arg[8][38];
  a16 = a16 * a90;
  a71 = a71 + a16;
  a18 = a18 + a71;
  a71 = a1 * a36;
  a71 = a71 - a14;
  a71 = a71 * a52;
  a16 = a1 * a35;
  a16 = a20 - a16;
  a16 = a16 * a59;
  a71 = a71 + a16;
  a1 = a1 / a3;
  a1 = a1 - a35;
  a1 = a1 * a45;
  a71 = a71 + a1;
  a1 = arg[11][4];
  a16 = arg[11][7];
  a16 = a16 - a1;
  a64 = a64 * a16;
  a1 = a1 + a64;
  a73 = a73 * a74;
  a72 = a72 * a32;
  a79 = a79 * a83;
  a72 = a72 + a79;
  a73 = a73 - a72;
  a81 = a81 * a78;
  a73 = a73 + a81;
  a82 = a82 * a85;
  a73 = a73 + a82;
  a84 = a84 * a69;
  a73 = a73 + a84;
  a84 = a1 - a73;
  a61 = a61 * a84;
  a61 = a1 + a61;
  a69 = arg[7][2];
  a84 = a84 * a87;
  a84 = a69 + a84;
  a76 = a76 * a84;
  a61 = a61 + a76;
  a70 = a70 * a61;
  a53 = a53 - a70;
  a71 = a71 + a53;
  a23 = a23 * a71;
  a53 = a10 * a36;
  a53 = a34 - a53;
  a53 = a53 * a52;
  a76 = a10 * a35;
  a76 = a76 - a54;
  a76 = a76 * a59;
  a53 = a53 + a76;
  a10 = a10 / a3;
  a10 = a36 - a10;
  a10 = a10 * a45;
  a53 = a53 + a10;
  a66 = a66 * a61;
  a47 = a47 - a66;
  a53 = a53 + a47;
  a38 = a38 * a53;
  a23 = a23 - a38;
  a18 = a18 + a23;
  res[0][2] = a18;
  a2 = a2 * a80;
  a80 = arg[8][41];
  a0 = a0 + a80;
  a0 = a0 * a28;
  a2 = a2 - a0;
  a25 = a30 * a25;
  a5 = a5 * a25;
  a11 = a11 * a25;
  a11 = a4 * a11;
  a5 = a5 + a11;
  a58 = a58 * a55;
  a4 = a4 * a58;
  a5 = a5 + a4;
  a13 = a99 * a13;
  a5 = a5 + a13;
  a99 = a99 * a15;
  a5 = a5 - a99;
  a9 = a9 * a96;
  a5 = a5 + a9;
  a17 = a17 * a96;
  a5 = a5 + a17;
  a5 = a5 - a8;
  a8 = arg[8][39];
  a8 = a8 * a91;
  a5 = a5 + a8;
  a2 = a2 + a5;
  a27 = a27 * a71;
  a60 = a60 * a53;
  a27 = a27 - a60;
  a2 = a2 + a27;
  res[0][3] = a2;
  a2 = arg[8][48];
  a27 = arg[8][50];
  a60 = a27 * a27;
  a53 = arg[8][46];
  a71 = arg[2][4];
  a5 = cd_vcos(a71);
  a8 = a5 * a5;
  a91 = a53 * a8;
  a17 = a60 * a91;
  a2 = a2 + a17;
  a17 = arg[8][51];
  a96 = a17 * a17;
  a91 = a91 * a96;
  a2 = a2 + a91;
  a91 = cd_vsin(a71);
  a9 = a91 * a91;
  a99 = a53 * a9;
  a60 = a60 * a99;
  a2 = a2 + a60;
  a96 = a96 * a99;
  a2 = a2 + a96;
  a96 = arg[8][44];
  a99 = a96 * a96;
  a60 = arg[8][47];
  a99 = a99 * a60;
  a8 = a8 * a99;
  a2 = a2 + a8;
  a9 = a9 * a99;
  a2 = a2 + a9;
  a9 = a5 * a96;
  a99 = arg[8][53];
  a8 = arg[2][5];
  a71 = a71 + a8;
  a8 = cd_vsin(a71);
  a15 = a60 * a8;
  a13 = a99 * a15;
  a4 = a9 * a13;
  a58 = cd_splat(2.0) * a4;
  a2 = a2 - a58;
  a58 = arg[8][52];
  a71 = cd_vcos(a71);
  a55 = a71 * a60;
  a11 = a58 * a55;
  a25 = a9 * a11;
  a0 = cd_splat(2.0) * a25;
  a2 = a2 + a0;
  a0 = a96 * a91;
  a55 = a99 * a55;
  a28 = a0 * a55;
  a80 = cd_splat(2.0) * a28;
  a2 = a2 + a80;
  a15 = a58 * a15;
  a80 = a0 * a15;
  a18 = cd_splat(2.0) * a80;
  a2 = a2 + a18;
  a18 = arg[8][49];
  a23 = a58 * a58;
  a38 = a71 * a71;
  a38 = a38 * a60;
  a47 = a23 * a38;
  a18 = a18 + a47;
  a47 = a99 * a99;
  a38 = a38 * a47;
  a18 = a18 + a38;
  a38 = a8 * a8;
  a38 = a60 * a38;
  a23 = a23 * a38;
  a18 = a18 + a23;
  a47 = a47 * a38;
  a18 = a18 + a47;
  a2 = a2 + a18;
  a47 = arg[8][61];
  a2 = a2 + a47;
  a47 = arg[8][45];
  a38 = a71 * a47;
  a47 = a47 * a8;
  a23 = a9 + a38;
  a61 = a47 * a23;
  a10 = a0 + a47;
  a76 = a10 * a38;
  a61 = a61 - a76;
  a76 = a38 / a61;
  a87 = a19 * a41;
  a29 = a29 - a87;
  a87 = a48 * a39;
  a29 = a29 - a87;
  a87 = arg[3][4];
  a82 = arg[3][5];
  a85 = a87 * a82;
  a85 = cd_splat(2.0) * a85;
  a81 = a38 * a85;
  a78 = a87 * a87;
  a72 = a38 * a78;
  a81 = a81 + a72;
  a72 = a82 * a82;
  a79 = a38 * a72;
  a81 = a81 + a79;
  a79 = a9 * a78;
  a81 = a81 + a79;
  a29 = a29 + a81;
  a76 = a76 * a29;
  a81 = a47 / a61;
  a41 = a39 * a41;
  a56 = a56 + a41;
  a48 = a48 * a19;
  a56 = a56 - a48;
  a48 = a85 * a47;
  a41 = a0 * a78;
  a48 = a48 + a41;
  a78 = a47 * a78;
  a48 = a48 + a78;
  a78 = a47 * a72;
  a48 = a48 + a78;
  a56 = a56 + a48;
  a81 = a81 * a56;
  a76 = a76 + a81;
  a2 = a2 * a76;
  a25 = a25 - a4;
  a25 = a25 + a28;
  a25 = a25 + a80;
  a25 = a25 + a18;
  a80 = a23 / a61;
  a80 = a80 * a29;
  a61 = a10 / a61;
  a61 = a61 * a56;
  a80 = a80 + a61;
  a61 = a25 * a80;
  a2 = a2 - a61;
  a61 = a5 * a17;
  a61 = a61 * a30;
  a61 = a61 * a53;
  a56 = a44 * a53;
  a56 = a27 * a56;
  a5 = a5 * a56;
  a61 = a61 - a5;
  a5 = cd_splat(2.0) * a71;
  a5 = a5 * a58;
  a5 = a5 * a96;
  a5 = a5 * a60;
  a5 = a5 * a91;
  a5 = a5 * a87;
  a5 = a5 * a82;
  a61 = a61 + a5;
  a5 = a71 * a58;
  a5 = a5 * a96;
  a5 = a5 * a60;
  a5 = a5 * a91;
  a5 = a5 * a72;
  a61 = a61 + a5;
  a5 = a71 * a99;
  a56 = a5 * a30;
  a56 = a56 * a60;
  a61 = a61 + a56;
  a27 = a27 * a30;
  a27 = a27 * a53;
  a27 = a27 * a91;
  a61 = a61 + a27;
  a17 = a17 * a44;
  a17 = a17 * a53;
  a17 = a17 * a91;
  a61 = a61 + a17;
  a17 = a58 * a30;
  a17 = a17 * a60;
  a17 = a17 * a8;
  a61 = a61 + a17;
  a17 = a99 * a44;
  a17 = a17 * a60;
  a17 = a17 * a8;
  a61 = a61 + a17;
  a96 = a30 * a96;
  a96 = a96 * a60;
  a96 = a96 * a91;
  a61 = a61 + a96;
  a44 = a44 * a60;
  a96 = a9 * a44;
  a61 = a61 - a96;
  a96 = a85 * a13;
  a96 = a96 * a0;
  a61 = a61 - a96;
  a0 = a13 * a0;
  a0 = a0 * a72;
  a61 = a61 - a0;
  a72 = a9 * a72;
  a0 = a55 * a72;
  a61 = a61 - a0;
  a9 = a9 * a85;
  a85 = a55 * a9;
  a61 = a61 - a85;
  a72 = a15 * a72;
  a61 = a61 - a72;
  a9 = a15 * a9;
  a61 = a61 - a9;
  a9 = a58 * a44;
  a71 = a71 * a9;
  a61 = a61 - a71;
  a9 = arg[8][59];
  a9 = a9 * a87;
  a61 = a61 + a9;
  a2 = a2 + a61;
  a61 = a39 * a36;
  a61 = a61 - a14;
  a61 = a61 * a52;
  a14 = a39 * a35;
  a20 = a20 - a14;
  a20 = a20 * a59;
  a61 = a61 + a20;
  a39 = a39 / a3;
  a39 = a39 - a35;
  a39 = a39 * a45;
  a61 = a61 + a39;
  a63 = a63 + a70;
  a61 = a61 + a63;
  a23 = a23 * a61;
  a63 = a19 * a36;
  a34 = a34 - a63;
  a34 = a34 * a52;
  a35 = a19 * a35;
  a35 = a35 - a54;
  a35 = a35 * a59;
  a34 = a34 + a35;
  a19 = a19 / a3;
  a36 = a36 - a19;
  a36 = a36 * a45;
  a34 = a34 + a36;
  a43 = a43 + a66;
  a34 = a34 + a43;
  a10 = a10 * a34;
  a23 = a23 - a10;
  a2 = a2 + a23;
  res[0][4] = a2;
  a25 = a25 * a76;
  a76 = arg[8][62];
  a18 = a18 + a76;
  a18 = a18 * a80;
  a25 = a25 - a18;
  a30 = a30 * a60;
  a5 = a5 * a30;
  a58 = a58 * a30;
  a58 = a8 * a58;
  a5 = a5 + a58;
  a99 = a99 * a44;
  a8 = a8 * a99;
  a5 = a5 + a8;
  a13 = a41 * a13;
  a5 = a5 + a13;
  a41 = a41 * a11;
  a5 = a5 - a41;
  a55 = a55 * a79;
  a5 = a5 + a55;
  a15 = a15 * a79;
  a5 = a5 + a15;
  a5 = a5 - a71;
  a71 = arg[8][60];
  a71 = a71 * a82;
  a5 = a5 + a71;
  a25 = a25 + a5;
  a38 = a38 * a61;
  a47 = a47 * a34;
  a38 = a38 - a47;
  a25 = a25 + a38;
  res[0][5] = a25;
  a25 = arg[6][0];
  a25 = cd_b2d(a25 != a42);
  a65 = cd_vif0(a25, a65);
  a42 = cd_b2d(a25 == cd_splat(0.0));
  a86 = cd_vif0(a42, a86);
  a65 = a65 + a86;
  res[1][0] = a65;
  a68 = cd_vif0(a25, a68);
  a62 = cd_vif0(a42, a62);
  a68 = a68 + a62;
  res[1][1] = a68;
  a84 = cd_vif0(a25, a84);
  a69 = cd_vif0(a42, a69);
  a84 = a84 + a69;
  res[1][2] = a84;
  a84 = cd_vcos(a49);
  a69 = a84 * a37;
  a49 = cd_vsin(a49);
  a68 = a49 * a40;
  a69 = a69 - a68;
  a69 = a33 + a69;
  res[2][0] = a69;
  a37 = a49 * a37;
  a40 = a84 * a40;
  a37 = a37 + a40;
  a37 = a57 + a37;
  res[2][1] = a37;
  a37 = a84 * a26;
  a40 = a49 * a31;
  a37 = a37 - a40;
  a37 = a33 + a37;
  res[2][2] = a37;
  a26 = a49 * a26;
  a31 = a84 * a31;
  a26 = a26 + a31;
  a26 = a57 + a26;
  res[2][3] = a26;
  a26 = a84 * a51;
  a31 = a49 * a7;
  a26 = a26 - a31;
  a33 = a33 + a26;
  res[2][4] = a33;
  a49 = a49 * a51;
  a84 = a84 * a7;
  a49 = a49 + a84;
  a57 = a57 + a49;
  res[2][5] = a57;
  res[3][0] = a46;
  res[3][1] = a88;
  res[3][2] = a1;
  a75 = cd_vif0(a25, a75);
  a1 = cd_splat(NAN);
  a42 = cd_vif0(a42, a1);
  a75 = a75 + a42;
  res[4][0] = a75;
  a77 = cd_vif0(a25, a77);
  a77 = a77 + a42;
  res[4][1] = a77;
  a25 = cd_vif0(a25, a73);
  a25 = a25 + a42;
  res[4][2] = a25;
}

CASADI_SYMBOL_EXPORT int three_arm_law_oic_lanes(void) { return CD_LANES; }
