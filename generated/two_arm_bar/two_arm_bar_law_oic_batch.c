/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'oic' (oic.py, sha256 3979989b0f79f577) for system 'two_arm_bar'. SIMD lanes.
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

void two_arm_bar_law_oic_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73;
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
  a32 = arg[3][4];
  a32 = a31 - a32;
  a32 = a30 * a32;
  a33 = arg[9][1];
  a34 = arg[10][0];
  a35 = arg[2][4];
  a35 = a34 - a35;
  a35 = a33 * a35;
  a32 = a32 + a35;
  a35 = arg[4][0];
  a32 = a32 + a35;
  a36 = arg[9][0];
  a32 = a32 / a36;
  a32 = a29 + a32;
  a37 = arg[2][6];
  a38 = cd_vsin(a37);
  a39 = arg[8][12];
  a40 = a38 * a39;
  a41 = cd_vcos(a37);
  a42 = arg[8][13];
  a43 = a41 * a42;
  a40 = a40 + a43;
  a43 = arg[10][8];
  a44 = cd_splat(0.0);
  a45 = arg[9][3];
  a46 = cd_b2d(a44 < a45);
  a45 = cd_vif0(a46, a45);
  a46 = cd_b2d(a46 == cd_splat(0.0));
  a47 = arg[8][43];
  a48 = arg[8][42];
  a49 = a47 / a48;
  a49 = cd_vsqrt(a49);
  a46 = cd_vif0(a46, a49);
  a45 = a45 + a46;
  a45 = a45 * a45;
  a46 = a30 * a45;
  a49 = arg[10][5];
  a50 = arg[3][6];
  a51 = a49 - a50;
  a46 = a46 * a51;
  a51 = a33 * a45;
  a52 = arg[10][2];
  a37 = a52 - a37;
  a51 = a51 * a37;
  a46 = a46 + a51;
  a51 = arg[4][2];
  a46 = a46 + a51;
  a45 = a36 * a45;
  a46 = a46 / a45;
  a46 = a43 + a46;
  a45 = a40 * a46;
  a45 = a32 - a45;
  a50 = a50 * a50;
  a37 = a41 * a39;
  a53 = a38 * a42;
  a37 = a37 - a53;
  a53 = a50 * a37;
  a45 = a45 - a53;
  a53 = arg[3][0];
  a54 = arg[3][1];
  a55 = a53 * a54;
  a55 = cd_splat(2.0) * a55;
  a56 = a24 * a55;
  a57 = a53 * a53;
  a58 = a24 * a57;
  a56 = a56 + a58;
  a58 = a54 * a54;
  a59 = a24 * a58;
  a56 = a56 + a59;
  a59 = a10 * a57;
  a56 = a56 + a59;
  a45 = a45 + a56;
  a28 = a28 * a45;
  a56 = a25 / a26;
  a60 = arg[10][7];
  a61 = arg[10][4];
  a62 = arg[3][5];
  a62 = a61 - a62;
  a30 = a30 * a62;
  a62 = arg[10][1];
  a63 = arg[2][5];
  a63 = a62 - a63;
  a33 = a33 * a63;
  a30 = a30 + a33;
  a33 = arg[4][1];
  a30 = a30 + a33;
  a30 = a30 / a36;
  a30 = a60 + a30;
  a36 = a37 * a46;
  a36 = a30 + a36;
  a63 = a50 * a40;
  a36 = a36 - a63;
  a63 = a55 * a25;
  a64 = a19 * a57;
  a63 = a63 + a64;
  a57 = a25 * a57;
  a63 = a63 + a57;
  a57 = a25 * a58;
  a63 = a63 + a57;
  a36 = a36 + a63;
  a56 = a56 * a36;
  a28 = a28 + a56;
  a0 = a0 * a28;
  a18 = a18 - a14;
  a18 = a18 + a20;
  a18 = a18 + a21;
  a18 = a18 + a22;
  a21 = a23 / a26;
  a21 = a21 * a45;
  a26 = a27 / a26;
  a26 = a26 * a36;
  a21 = a21 + a26;
  a26 = a18 * a21;
  a0 = a0 - a26;
  a26 = a5 * a8;
  a36 = arg[8][44];
  a26 = a26 * a36;
  a26 = a26 * a3;
  a45 = arg[8][45];
  a20 = a45 * a3;
  a20 = a1 * a20;
  a5 = a5 * a20;
  a26 = a26 - a5;
  a5 = cd_splat(2.0) * a4;
  a5 = a5 * a15;
  a5 = a5 * a9;
  a5 = a5 * a2;
  a5 = a5 * a7;
  a5 = a5 * a53;
  a5 = a5 * a54;
  a26 = a26 + a5;
  a5 = a4 * a15;
  a5 = a5 * a9;
  a5 = a5 * a2;
  a5 = a5 * a7;
  a5 = a5 * a58;
  a26 = a26 + a5;
  a5 = a4 * a11;
  a20 = a5 * a36;
  a20 = a20 * a2;
  a26 = a26 + a20;
  a1 = a1 * a36;
  a1 = a1 * a3;
  a1 = a1 * a7;
  a26 = a26 + a1;
  a8 = a8 * a45;
  a8 = a8 * a3;
  a8 = a8 * a7;
  a26 = a26 + a8;
  a8 = a15 * a36;
  a8 = a8 * a2;
  a8 = a8 * a6;
  a26 = a26 + a8;
  a8 = a11 * a45;
  a8 = a8 * a2;
  a8 = a8 * a6;
  a26 = a26 + a8;
  a9 = a36 * a9;
  a9 = a9 * a2;
  a9 = a9 * a7;
  a26 = a26 + a9;
  a9 = a45 * a2;
  a7 = a10 * a9;
  a26 = a26 - a7;
  a7 = a55 * a13;
  a7 = a7 * a19;
  a26 = a26 - a7;
  a19 = a13 * a19;
  a19 = a19 * a58;
  a26 = a26 - a19;
  a58 = a10 * a58;
  a19 = a16 * a58;
  a26 = a26 - a19;
  a10 = a10 * a55;
  a55 = a16 * a10;
  a26 = a26 - a55;
  a58 = a12 * a58;
  a26 = a26 - a58;
  a10 = a12 * a10;
  a26 = a26 - a10;
  a10 = a15 * a9;
  a4 = a4 * a10;
  a26 = a26 - a4;
  a10 = arg[8][17];
  a10 = a10 * a53;
  a26 = a26 + a10;
  a0 = a0 + a26;
  a26 = arg[8][33];
  a10 = a38 * a26;
  a53 = arg[8][34];
  a58 = a41 * a53;
  a10 = a10 + a58;
  a58 = a40 + a10;
  a55 = cd_splat(2.0);
  a58 = a58 / a55;
  a19 = a40 * a40;
  a7 = a37 * a37;
  a19 = a19 + a7;
  a7 = a10 * a10;
  a19 = a19 + a7;
  a41 = a41 * a26;
  a38 = a38 * a53;
  a41 = a41 - a38;
  a38 = a41 * a41;
  a19 = a19 + a38;
  a38 = a58 * a58;
  a38 = cd_splat(2.0) * a38;
  a7 = a37 + a41;
  a7 = a7 / a55;
  a55 = a7 * a7;
  a55 = cd_splat(2.0) * a55;
  a38 = a38 + a55;
  a19 = a19 - a38;
  a38 = a58 / a19;
  a55 = a37 * a38;
  a8 = a7 * a38;
  a55 = a55 - a8;
  a3 = a48 * a32;
  a1 = a48 * a36;
  a3 = a3 - a1;
  a3 = a3 - a35;
  a55 = a55 * a3;
  a35 = cd_splat(0.5);
  a1 = a7 / a19;
  a7 = a7 * a1;
  a7 = a35 + a7;
  a20 = a37 * a1;
  a20 = a7 - a20;
  a14 = a48 * a30;
  a48 = a48 * a45;
  a14 = a14 - a48;
  a14 = a14 - a33;
  a20 = a20 * a14;
  a55 = a55 + a20;
  a20 = a37 / a19;
  a20 = a20 - a1;
  a47 = a47 * a46;
  a47 = a47 - a51;
  a20 = a20 * a47;
  a55 = a55 + a20;
  a20 = a10 - a40;
  a37 = a41 - a37;
  a51 = a37 * a37;
  a33 = a20 * a20;
  a51 = a51 + a33;
  a51 = cd_vsqrt(a51);
  a20 = a20 / a51;
  a33 = arg[11][2];
  a48 = arg[11][1];
  a56 = cd_b2d(a44 < a48);
  a63 = arg[0][0];
  a57 = arg[11][0];
  a65 = a63 - a57;
  a65 = a65 / a48;
  a65 = cd_vfmax(a65, a44);
  a48 = cd_splat(1.0);
  a65 = cd_vfmin(a65, a48);
  a65 = cd_vif0(a56, a65);
  a56 = cd_b2d(a56 == cd_splat(0.0));
  a63 = cd_b2d(a63 < a57);
  a63 = cd_b2d(a63 == cd_splat(0.0));
  a63 = cd_vif0(a63, a48);
  a56 = cd_vif0(a56, a63);
  a65 = a65 + a56;
  a56 = arg[11][3];
  a56 = a56 - a33;
  a65 = a65 * a56;
  a33 = a33 + a65;
  a65 = arg[9][4];
  a37 = a37 / a51;
  a51 = a37 * a37;
  a56 = a20 * a20;
  a63 = a51 + a56;
  a63 = a63 + a51;
  a63 = a63 + a56;
  a56 = a37 / a63;
  a51 = arg[5][2];
  a51 = a56 * a51;
  a48 = arg[5][0];
  a56 = a56 * a48;
  a63 = a20 / a63;
  a48 = arg[5][1];
  a48 = a63 * a48;
  a56 = a56 + a48;
  a51 = a51 - a56;
  a56 = arg[5][3];
  a63 = a63 * a56;
  a51 = a51 + a63;
  a63 = a33 - a51;
  a65 = a65 * a63;
  a65 = a33 + a65;
  a56 = arg[9][5];
  a48 = arg[7][0];
  a57 = arg[1][0];
  a63 = a63 * a57;
  a63 = a48 + a63;
  a56 = a56 * a63;
  a65 = a65 + a56;
  a20 = a20 * a65;
  a55 = a55 - a20;
  a23 = a23 * a55;
  a56 = a58 * a38;
  a35 = a35 + a56;
  a56 = a40 * a38;
  a56 = a35 - a56;
  a56 = a56 * a3;
  a57 = a40 * a1;
  a58 = a58 * a1;
  a57 = a57 - a58;
  a57 = a57 * a14;
  a56 = a56 + a57;
  a40 = a40 / a19;
  a40 = a38 - a40;
  a40 = a40 * a47;
  a56 = a56 + a40;
  a37 = a37 * a65;
  a56 = a56 - a37;
  a27 = a27 * a56;
  a23 = a23 - a27;
  a0 = a0 + a23;
  res[0][0] = a0;
  a18 = a18 * a28;
  a28 = arg[8][20];
  a22 = a22 + a28;
  a22 = a22 * a21;
  a18 = a18 - a22;
  a2 = a36 * a2;
  a5 = a5 * a2;
  a15 = a15 * a2;
  a15 = a6 * a15;
  a5 = a5 + a15;
  a11 = a11 * a9;
  a6 = a6 * a11;
  a5 = a5 + a6;
  a13 = a64 * a13;
  a5 = a5 + a13;
  a64 = a64 * a17;
  a5 = a5 - a64;
  a16 = a16 * a59;
  a5 = a5 + a16;
  a12 = a12 * a59;
  a5 = a5 + a12;
  a5 = a5 - a4;
  a4 = arg[8][18];
  a4 = a4 * a54;
  a5 = a5 + a4;
  a18 = a18 + a5;
  a24 = a24 * a55;
  a25 = a25 * a56;
  a24 = a24 - a25;
  a18 = a18 + a24;
  res[0][1] = a18;
  a18 = arg[8][27];
  a24 = arg[8][29];
  a25 = a24 * a24;
  a56 = arg[8][25];
  a55 = arg[2][2];
  a5 = cd_vcos(a55);
  a4 = a5 * a5;
  a54 = a56 * a4;
  a12 = a25 * a54;
  a18 = a18 + a12;
  a12 = arg[8][30];
  a59 = a12 * a12;
  a54 = a54 * a59;
  a18 = a18 + a54;
  a54 = cd_vsin(a55);
  a16 = a54 * a54;
  a64 = a56 * a16;
  a25 = a25 * a64;
  a18 = a18 + a25;
  a59 = a59 * a64;
  a18 = a18 + a59;
  a59 = arg[8][23];
  a64 = a59 * a59;
  a25 = arg[8][26];
  a64 = a64 * a25;
  a4 = a4 * a64;
  a18 = a18 + a4;
  a16 = a16 * a64;
  a18 = a18 + a16;
  a16 = a5 * a59;
  a64 = arg[8][32];
  a4 = arg[2][3];
  a55 = a55 + a4;
  a4 = cd_vsin(a55);
  a17 = a25 * a4;
  a13 = a64 * a17;
  a6 = a16 * a13;
  a11 = cd_splat(2.0) * a6;
  a18 = a18 - a11;
  a11 = arg[8][31];
  a55 = cd_vcos(a55);
  a9 = a55 * a25;
  a15 = a11 * a9;
  a2 = a16 * a15;
  a22 = cd_splat(2.0) * a2;
  a18 = a18 + a22;
  a22 = a59 * a54;
  a9 = a64 * a9;
  a21 = a22 * a9;
  a28 = cd_splat(2.0) * a21;
  a18 = a18 + a28;
  a17 = a11 * a17;
  a28 = a22 * a17;
  a0 = cd_splat(2.0) * a28;
  a18 = a18 + a0;
  a0 = arg[8][28];
  a23 = a11 * a11;
  a27 = a55 * a55;
  a27 = a27 * a25;
  a65 = a23 * a27;
  a0 = a0 + a65;
  a65 = a64 * a64;
  a27 = a27 * a65;
  a0 = a0 + a27;
  a27 = a4 * a4;
  a27 = a25 * a27;
  a23 = a23 * a27;
  a0 = a0 + a23;
  a65 = a65 * a27;
  a0 = a0 + a65;
  a18 = a18 + a0;
  a65 = arg[8][40];
  a18 = a18 + a65;
  a65 = arg[8][24];
  a27 = a55 * a65;
  a65 = a65 * a4;
  a23 = a16 + a27;
  a40 = a65 * a23;
  a57 = a22 + a65;
  a66 = a57 * a27;
  a40 = a40 - a66;
  a66 = a27 / a40;
  a67 = a10 * a46;
  a32 = a32 - a67;
  a67 = a50 * a41;
  a32 = a32 - a67;
  a67 = arg[3][2];
  a68 = arg[3][3];
  a69 = a67 * a68;
  a69 = cd_splat(2.0) * a69;
  a70 = a27 * a69;
  a71 = a67 * a67;
  a72 = a27 * a71;
  a70 = a70 + a72;
  a72 = a68 * a68;
  a73 = a27 * a72;
  a70 = a70 + a73;
  a73 = a16 * a71;
  a70 = a70 + a73;
  a32 = a32 + a70;
  a66 = a66 * a32;
  a70 = a65 / a40;
  a46 = a41 * a46;
  a30 = a30 + a46;
  a50 = a50 * a10;
  a30 = a30 - a50;
  a50 = a69 * a65;
  a46 = a22 * a71;
  a50 = a50 + a46;
  a71 = a65 * a71;
  a50 = a50 + a71;
  a71 = a65 * a72;
  a50 = a50 + a71;
  a30 = a30 + a50;
  a70 = a70 * a30;
  a66 = a66 + a70;
  a18 = a18 * a66;
  a2 = a2 - a6;
  a2 = a2 + a21;
  a2 = a2 + a28;
  a2 = a2 + a0;
  a28 = a23 / a40;
  a28 = a28 * a32;
  a40 = a57 / a40;
  a40 = a40 * a30;
  a28 = a28 + a40;
  a40 = a2 * a28;
  a18 = a18 - a40;
  a40 = a5 * a12;
  a40 = a40 * a36;
  a40 = a40 * a56;
  a30 = a45 * a56;
  a30 = a24 * a30;
  a5 = a5 * a30;
  a40 = a40 - a5;
  a5 = cd_splat(2.0) * a55;
  a5 = a5 * a11;
  a5 = a5 * a59;
  a5 = a5 * a25;
  a5 = a5 * a54;
  a5 = a5 * a67;
  a5 = a5 * a68;
  a40 = a40 + a5;
  a5 = a55 * a11;
  a5 = a5 * a59;
  a5 = a5 * a25;
  a5 = a5 * a54;
  a5 = a5 * a72;
  a40 = a40 + a5;
  a5 = a55 * a64;
  a30 = a5 * a36;
  a30 = a30 * a25;
  a40 = a40 + a30;
  a24 = a24 * a36;
  a24 = a24 * a56;
  a24 = a24 * a54;
  a40 = a40 + a24;
  a12 = a12 * a45;
  a12 = a12 * a56;
  a12 = a12 * a54;
  a40 = a40 + a12;
  a12 = a11 * a36;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a40 = a40 + a12;
  a12 = a64 * a45;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a40 = a40 + a12;
  a59 = a36 * a59;
  a59 = a59 * a25;
  a59 = a59 * a54;
  a40 = a40 + a59;
  a45 = a45 * a25;
  a59 = a16 * a45;
  a40 = a40 - a59;
  a59 = a69 * a13;
  a59 = a59 * a22;
  a40 = a40 - a59;
  a22 = a13 * a22;
  a22 = a22 * a72;
  a40 = a40 - a22;
  a72 = a16 * a72;
  a22 = a9 * a72;
  a40 = a40 - a22;
  a16 = a16 * a69;
  a69 = a9 * a16;
  a40 = a40 - a69;
  a72 = a17 * a72;
  a40 = a40 - a72;
  a16 = a17 * a16;
  a40 = a40 - a16;
  a16 = a11 * a45;
  a55 = a55 * a16;
  a40 = a40 - a55;
  a16 = arg[8][38];
  a16 = a16 * a67;
  a40 = a40 + a16;
  a18 = a18 + a40;
  a40 = a41 * a38;
  a40 = a40 - a8;
  a40 = a40 * a3;
  a8 = a41 * a1;
  a7 = a7 - a8;
  a7 = a7 * a14;
  a40 = a40 + a7;
  a41 = a41 / a19;
  a41 = a41 - a1;
  a41 = a41 * a47;
  a40 = a40 + a41;
  a40 = a40 + a20;
  a23 = a23 * a40;
  a20 = a10 * a38;
  a35 = a35 - a20;
  a35 = a35 * a3;
  a1 = a10 * a1;
  a1 = a1 - a58;
  a1 = a1 * a14;
  a35 = a35 + a1;
  a10 = a10 / a19;
  a38 = a38 - a10;
  a38 = a38 * a47;
  a35 = a35 + a38;
  a35 = a35 + a37;
  a57 = a57 * a35;
  a23 = a23 - a57;
  a18 = a18 + a23;
  res[0][2] = a18;
  a2 = a2 * a66;
  a66 = arg[8][41];
  a0 = a0 + a66;
  a0 = a0 * a28;
  a2 = a2 - a0;
  a36 = a36 * a25;
  a5 = a5 * a36;
  a11 = a11 * a36;
  a11 = a4 * a11;
  a5 = a5 + a11;
  a64 = a64 * a45;
  a4 = a4 * a64;
  a5 = a5 + a4;
  a13 = a46 * a13;
  a5 = a5 + a13;
  a46 = a46 * a15;
  a5 = a5 - a46;
  a9 = a9 * a73;
  a5 = a5 + a9;
  a17 = a17 * a73;
  a5 = a5 + a17;
  a5 = a5 - a55;
  a55 = arg[8][39];
  a55 = a55 * a68;
  a5 = a5 + a55;
  a2 = a2 + a5;
  a27 = a27 * a40;
  a65 = a65 * a35;
  a27 = a27 - a65;
  a2 = a2 + a27;
  res[0][3] = a2;
  a2 = arg[6][0];
  a2 = cd_b2d(a2 != a44);
  a63 = cd_vif0(a2, a63);
  a44 = cd_b2d(a2 == cd_splat(0.0));
  a48 = cd_vif0(a44, a48);
  a63 = a63 + a48;
  res[1][0] = a63;
  a63 = cd_vcos(a52);
  a48 = a63 * a39;
  a27 = cd_vsin(a52);
  a65 = a27 * a42;
  a48 = a48 - a65;
  a48 = a34 + a48;
  res[2][0] = a48;
  a39 = a27 * a39;
  a42 = a63 * a42;
  a39 = a39 + a42;
  a39 = a62 + a39;
  res[2][1] = a39;
  a39 = a63 * a26;
  a42 = a27 * a53;
  a39 = a39 - a42;
  a39 = a34 + a39;
  res[2][2] = a39;
  a27 = a27 * a26;
  a63 = a63 * a53;
  a27 = a27 + a63;
  a27 = a62 + a27;
  res[2][3] = a27;
  res[3][0] = a33;
  a2 = cd_vif0(a2, a51);
  a51 = cd_splat(NAN);
  a44 = cd_vif0(a44, a51);
  a2 = a2 + a44;
  res[4][0] = a2;
  res[5][0] = a34;
  res[5][1] = a62;
  res[5][2] = a52;
  res[5][3] = a31;
  res[5][4] = a61;
  res[5][5] = a49;
  res[5][6] = a29;
  res[5][7] = a60;
  res[5][8] = a43;
}

CASADI_SYMBOL_EXPORT int two_arm_bar_law_oic_lanes(void) { return CD_LANES; }
