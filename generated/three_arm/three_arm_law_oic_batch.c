/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'oic' (oic.py, sha256 3979989b0f79f577) for system 'three_arm'. SIMD lanes.
 * inputs hash 27601105c602209a; regenerated from derive/ and the law file. */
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
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105;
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
  a32 = a31 - a32;
  a32 = a30 * a32;
  a33 = arg[9][1];
  a34 = arg[10][0];
  a35 = arg[2][6];
  a35 = a34 - a35;
  a35 = a33 * a35;
  a32 = a32 + a35;
  a35 = arg[4][0];
  a32 = a32 + a35;
  a36 = arg[9][0];
  a32 = a32 / a36;
  a32 = a29 + a32;
  a37 = arg[2][8];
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
  a47 = arg[8][64];
  a48 = arg[8][63];
  a49 = a47 / a48;
  a49 = cd_vsqrt(a49);
  a46 = cd_vif0(a46, a49);
  a45 = a45 + a46;
  a45 = a45 * a45;
  a46 = a30 * a45;
  a49 = arg[10][5];
  a50 = arg[3][8];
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
  a62 = arg[3][7];
  a62 = a61 - a62;
  a30 = a30 * a62;
  a62 = arg[10][1];
  a63 = arg[2][7];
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
  a36 = arg[8][65];
  a26 = a26 * a36;
  a26 = a26 * a3;
  a45 = arg[8][66];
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
  a55 = arg[8][54];
  a19 = a38 * a55;
  a7 = arg[8][55];
  a8 = a41 * a7;
  a19 = a19 + a8;
  a58 = a58 + a19;
  a8 = cd_splat(3.0);
  a58 = a58 / a8;
  a3 = a40 * a40;
  a1 = a37 * a37;
  a3 = a3 + a1;
  a1 = a10 * a10;
  a3 = a3 + a1;
  a1 = a41 * a26;
  a20 = a38 * a53;
  a1 = a1 - a20;
  a20 = a1 * a1;
  a3 = a3 + a20;
  a20 = a19 * a19;
  a3 = a3 + a20;
  a41 = a41 * a55;
  a38 = a38 * a7;
  a41 = a41 - a38;
  a38 = a41 * a41;
  a3 = a3 + a38;
  a38 = a58 * a58;
  a38 = a8 * a38;
  a20 = a37 + a1;
  a20 = a20 + a41;
  a20 = a20 / a8;
  a14 = a20 * a20;
  a8 = a8 * a14;
  a38 = a38 + a8;
  a3 = a3 - a38;
  a38 = a58 / a3;
  a8 = a37 * a38;
  a14 = a20 * a38;
  a8 = a8 - a14;
  a56 = a48 * a32;
  a63 = a48 * a36;
  a56 = a56 - a63;
  a56 = a56 - a35;
  a8 = a8 * a56;
  a35 = cd_splat(0.3333333333333333);
  a63 = a20 / a3;
  a20 = a20 * a63;
  a20 = a35 + a20;
  a57 = a37 * a63;
  a57 = a20 - a57;
  a65 = a48 * a30;
  a48 = a48 * a45;
  a65 = a65 - a48;
  a65 = a65 - a33;
  a57 = a57 * a65;
  a8 = a8 + a57;
  a57 = a37 / a3;
  a57 = a57 - a63;
  a47 = a47 * a46;
  a47 = a47 - a51;
  a57 = a57 * a47;
  a8 = a8 + a57;
  a57 = a10 - a40;
  a51 = a1 - a37;
  a33 = a51 * a51;
  a48 = a57 * a57;
  a33 = a33 + a48;
  a33 = cd_vsqrt(a33);
  a57 = a57 / a33;
  a48 = arg[11][2];
  a66 = arg[11][1];
  a67 = cd_b2d(a44 < a66);
  a68 = arg[0][0];
  a69 = arg[11][0];
  a70 = a68 - a69;
  a70 = a70 / a66;
  a70 = cd_vfmax(a70, a44);
  a66 = cd_splat(1.0);
  a70 = cd_vfmin(a70, a66);
  a70 = cd_vif0(a67, a70);
  a67 = cd_b2d(a67 == cd_splat(0.0));
  a68 = cd_b2d(a68 < a69);
  a68 = cd_b2d(a68 == cd_splat(0.0));
  a68 = cd_vif0(a68, a66);
  a67 = cd_vif0(a67, a68);
  a70 = a70 + a67;
  a67 = arg[11][5];
  a67 = a67 - a48;
  a67 = a70 * a67;
  a48 = a48 + a67;
  a67 = arg[9][4];
  a51 = a51 / a33;
  a33 = a51 * a51;
  a68 = a57 * a57;
  a66 = a33 + a68;
  a66 = a66 + a33;
  a66 = a66 + a68;
  a68 = a51 / a66;
  a37 = a41 - a37;
  a33 = a37 * a37;
  a69 = a19 - a40;
  a71 = a69 * a69;
  a33 = a33 + a71;
  a33 = cd_vsqrt(a33);
  a37 = a37 / a33;
  a71 = a37 * a51;
  a69 = a69 / a33;
  a33 = a69 * a57;
  a71 = a71 + a33;
  a71 = a71 / a66;
  a33 = a71 * a51;
  a72 = a37 * a37;
  a73 = a69 * a69;
  a74 = a72 + a73;
  a74 = a74 + a72;
  a74 = a74 + a73;
  a73 = a71 * a71;
  a73 = a73 * a66;
  a74 = a74 - a73;
  a73 = a33 / a74;
  a72 = a41 - a1;
  a75 = a72 * a72;
  a76 = a19 - a10;
  a77 = a76 * a76;
  a75 = a75 + a77;
  a75 = cd_vsqrt(a75);
  a72 = a72 / a75;
  a77 = a72 * a37;
  a76 = a76 / a75;
  a75 = a76 * a69;
  a77 = a77 + a75;
  a75 = a72 * a51;
  a78 = a76 * a57;
  a75 = a75 + a78;
  a75 = a75 / a66;
  a78 = a75 * a71;
  a78 = a78 * a66;
  a77 = a77 + a78;
  a77 = a77 / a74;
  a78 = a75 * a51;
  a79 = a77 * a33;
  a79 = a78 + a79;
  a79 = a79 - a72;
  a80 = a72 * a72;
  a81 = a76 * a76;
  a82 = a80 + a81;
  a82 = a82 + a80;
  a82 = a82 + a81;
  a81 = a75 * a75;
  a81 = a81 * a66;
  a80 = a77 * a77;
  a80 = a80 * a74;
  a81 = a81 + a80;
  a82 = a82 - a81;
  a79 = a79 / a82;
  a81 = a77 * a79;
  a73 = a73 + a81;
  a81 = a71 * a73;
  a80 = a75 * a79;
  a81 = a81 + a80;
  a81 = a68 + a81;
  a80 = arg[5][2];
  a81 = a81 * a80;
  a33 = a33 - a37;
  a83 = a33 / a74;
  a33 = a77 * a33;
  a78 = a78 + a33;
  a78 = a78 / a82;
  a33 = a77 * a78;
  a83 = a83 + a33;
  a33 = a71 * a83;
  a84 = a75 * a78;
  a33 = a33 + a84;
  a68 = a68 + a33;
  a33 = arg[5][0];
  a68 = a68 * a33;
  a66 = a57 / a66;
  a84 = a71 * a57;
  a85 = a84 - a69;
  a86 = a85 / a74;
  a87 = a75 * a57;
  a85 = a77 * a85;
  a85 = a87 + a85;
  a85 = a85 / a82;
  a88 = a77 * a85;
  a86 = a86 + a88;
  a88 = a71 * a86;
  a89 = a75 * a85;
  a88 = a88 + a89;
  a88 = a66 + a88;
  a89 = arg[5][1];
  a88 = a88 * a89;
  a68 = a68 + a88;
  a81 = a81 - a68;
  a68 = a84 / a74;
  a84 = a77 * a84;
  a87 = a87 + a84;
  a87 = a87 - a76;
  a87 = a87 / a82;
  a84 = a77 * a87;
  a68 = a68 + a84;
  a84 = a71 * a68;
  a88 = a75 * a87;
  a84 = a84 + a88;
  a66 = a66 + a84;
  a84 = arg[5][3];
  a66 = a66 * a84;
  a81 = a81 + a66;
  a66 = a37 / a74;
  a88 = a77 * a37;
  a88 = a72 - a88;
  a88 = a88 / a82;
  a90 = a77 * a88;
  a66 = a66 - a90;
  a90 = a71 * a66;
  a91 = a75 * a88;
  a90 = a90 - a91;
  a91 = arg[5][4];
  a90 = a90 * a91;
  a81 = a81 - a90;
  a74 = a69 / a74;
  a90 = a77 * a69;
  a90 = a76 - a90;
  a90 = a90 / a82;
  a77 = a77 * a90;
  a74 = a74 - a77;
  a71 = a71 * a74;
  a75 = a75 * a90;
  a71 = a71 - a75;
  a75 = arg[5][5];
  a71 = a71 * a75;
  a81 = a81 - a71;
  a71 = a48 - a81;
  a77 = a67 * a71;
  a77 = a48 + a77;
  a82 = arg[9][5];
  a92 = arg[7][0];
  a93 = arg[1][0];
  a71 = a71 * a93;
  a71 = a92 + a71;
  a94 = a82 * a71;
  a77 = a77 + a94;
  a57 = a57 * a77;
  a94 = arg[11][3];
  a95 = arg[11][6];
  a95 = a95 - a94;
  a95 = a70 * a95;
  a94 = a94 + a95;
  a83 = a83 * a33;
  a86 = a86 * a89;
  a83 = a83 + a86;
  a73 = a73 * a80;
  a83 = a83 - a73;
  a68 = a68 * a84;
  a83 = a83 - a68;
  a66 = a66 * a91;
  a83 = a83 + a66;
  a74 = a74 * a75;
  a83 = a83 + a74;
  a74 = a94 - a83;
  a66 = a67 * a74;
  a66 = a94 + a66;
  a68 = arg[7][1];
  a74 = a74 * a93;
  a74 = a68 + a74;
  a73 = a82 * a74;
  a66 = a66 + a73;
  a69 = a69 * a66;
  a73 = a57 + a69;
  a8 = a8 - a73;
  a23 = a23 * a8;
  a73 = a58 * a38;
  a35 = a35 + a73;
  a73 = a40 * a38;
  a73 = a35 - a73;
  a73 = a73 * a56;
  a86 = a40 * a63;
  a58 = a58 * a63;
  a86 = a86 - a58;
  a86 = a86 * a65;
  a73 = a73 + a86;
  a40 = a40 / a3;
  a40 = a38 - a40;
  a40 = a40 * a47;
  a73 = a73 + a40;
  a51 = a51 * a77;
  a37 = a37 * a66;
  a66 = a51 + a37;
  a73 = a73 - a66;
  a27 = a27 * a73;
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
  a24 = a24 * a8;
  a25 = a25 * a73;
  a24 = a24 - a25;
  a18 = a18 + a24;
  res[0][1] = a18;
  a18 = arg[8][27];
  a24 = arg[8][29];
  a25 = a24 * a24;
  a73 = arg[8][25];
  a8 = arg[2][2];
  a5 = cd_vcos(a8);
  a4 = a5 * a5;
  a54 = a73 * a4;
  a12 = a25 * a54;
  a18 = a18 + a12;
  a12 = arg[8][30];
  a59 = a12 * a12;
  a54 = a54 * a59;
  a18 = a18 + a54;
  a54 = cd_vsin(a8);
  a16 = a54 * a54;
  a64 = a73 * a16;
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
  a8 = a8 + a4;
  a4 = cd_vsin(a8);
  a17 = a25 * a4;
  a13 = a64 * a17;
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
  a27 = a8 * a8;
  a27 = a27 * a25;
  a66 = a23 * a27;
  a0 = a0 + a66;
  a66 = a64 * a64;
  a27 = a27 * a66;
  a0 = a0 + a27;
  a27 = a4 * a4;
  a27 = a25 * a27;
  a23 = a23 * a27;
  a0 = a0 + a23;
  a66 = a66 * a27;
  a0 = a0 + a66;
  a18 = a18 + a0;
  a66 = arg[8][40];
  a18 = a18 + a66;
  a66 = arg[8][24];
  a27 = a8 * a66;
  a66 = a66 * a4;
  a23 = a16 + a27;
  a77 = a66 * a23;
  a40 = a22 + a66;
  a86 = a40 * a27;
  a77 = a77 - a86;
  a86 = a27 / a77;
  a95 = a10 * a46;
  a95 = a32 - a95;
  a96 = a50 * a1;
  a95 = a95 - a96;
  a96 = arg[3][2];
  a97 = arg[3][3];
  a98 = a96 * a97;
  a98 = cd_splat(2.0) * a98;
  a99 = a27 * a98;
  a100 = a96 * a96;
  a101 = a27 * a100;
  a99 = a99 + a101;
  a101 = a97 * a97;
  a102 = a27 * a101;
  a99 = a99 + a102;
  a102 = a16 * a100;
  a99 = a99 + a102;
  a95 = a95 + a99;
  a86 = a86 * a95;
  a99 = a66 / a77;
  a103 = a1 * a46;
  a103 = a30 + a103;
  a104 = a50 * a10;
  a103 = a103 - a104;
  a104 = a98 * a66;
  a105 = a22 * a100;
  a104 = a104 + a105;
  a100 = a66 * a100;
  a104 = a104 + a100;
  a100 = a66 * a101;
  a104 = a104 + a100;
  a103 = a103 + a104;
  a99 = a99 * a103;
  a86 = a86 + a99;
  a18 = a18 * a86;
  a2 = a2 - a6;
  a2 = a2 + a21;
  a2 = a2 + a28;
  a2 = a2 + a0;
  a28 = a23 / a77;
  a28 = a28 * a95;
  a77 = a40 / a77;
  a77 = a77 * a103;
  a28 = a28 + a77;
  a77 = a2 * a28;
  a18 = a18 - a77;
  a77 = a5 * a12;
  a77 = a77 * a36;
  a77 = a77 * a73;
  a103 = a45 * a73;
  a103 = a24 * a103;
  a5 = a5 * a103;
  a77 = a77 - a5;
  a5 = cd_splat(2.0) * a8;
  a5 = a5 * a11;
  a5 = a5 * a59;
  a5 = a5 * a25;
  a5 = a5 * a54;
  a5 = a5 * a96;
  a5 = a5 * a97;
  a77 = a77 + a5;
  a5 = a8 * a11;
  a5 = a5 * a59;
  a5 = a5 * a25;
  a5 = a5 * a54;
  a5 = a5 * a101;
  a77 = a77 + a5;
  a5 = a8 * a64;
  a103 = a5 * a36;
  a103 = a103 * a25;
  a77 = a77 + a103;
  a24 = a24 * a36;
  a24 = a24 * a73;
  a24 = a24 * a54;
  a77 = a77 + a24;
  a12 = a12 * a45;
  a12 = a12 * a73;
  a12 = a12 * a54;
  a77 = a77 + a12;
  a12 = a11 * a36;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a77 = a77 + a12;
  a12 = a64 * a45;
  a12 = a12 * a25;
  a12 = a12 * a4;
  a77 = a77 + a12;
  a59 = a36 * a59;
  a59 = a59 * a25;
  a59 = a59 * a54;
  a77 = a77 + a59;
  a59 = a45 * a25;
  a54 = a16 * a59;
  a77 = a77 - a54;
  a54 = a98 * a13;
  a54 = a54 * a22;
  a77 = a77 - a54;
  a22 = a13 * a22;
  a22 = a22 * a101;
  a77 = a77 - a22;
  a101 = a16 * a101;
  a22 = a9 * a101;
  a77 = a77 - a22;
  a16 = a16 * a98;
  a98 = a9 * a16;
  a77 = a77 - a98;
  a101 = a17 * a101;
  a77 = a77 - a101;
  a16 = a17 * a16;
  a77 = a77 - a16;
  a16 = a11 * a59;
  a8 = a8 * a16;
  a77 = a77 - a8;
  a16 = arg[8][38];
  a16 = a16 * a96;
  a77 = a77 + a16;
  a18 = a18 + a77;
  a77 = a1 * a38;
  a77 = a77 - a14;
  a77 = a77 * a56;
  a16 = a1 * a63;
  a16 = a20 - a16;
  a16 = a16 * a65;
  a77 = a77 + a16;
  a1 = a1 / a3;
  a1 = a1 - a63;
  a1 = a1 * a47;
  a77 = a77 + a1;
  a1 = arg[11][4];
  a16 = arg[11][7];
  a16 = a16 - a1;
  a70 = a70 * a16;
  a1 = a1 + a70;
  a79 = a79 * a80;
  a78 = a78 * a33;
  a85 = a85 * a89;
  a78 = a78 + a85;
  a79 = a79 - a78;
  a87 = a87 * a84;
  a79 = a79 + a87;
  a88 = a88 * a91;
  a79 = a79 + a88;
  a90 = a90 * a75;
  a79 = a79 + a90;
  a90 = a1 - a79;
  a67 = a67 * a90;
  a67 = a1 + a67;
  a75 = arg[7][2];
  a90 = a90 * a93;
  a90 = a75 + a90;
  a82 = a82 * a90;
  a67 = a67 + a82;
  a76 = a76 * a67;
  a57 = a57 - a76;
  a77 = a77 + a57;
  a23 = a23 * a77;
  a57 = a10 * a38;
  a57 = a35 - a57;
  a57 = a57 * a56;
  a82 = a10 * a63;
  a82 = a82 - a58;
  a82 = a82 * a65;
  a57 = a57 + a82;
  a10 = a10 / a3;
  a10 = a38 - a10;
  a10 = a10 * a47;
  a57 = a57 + a10;
  a72 = a72 * a67;
  a51 = a51 - a72;
  a57 = a57 + a51;
  a40 = a40 * a57;
  a23 = a23 - a40;
  a18 = a18 + a23;
  res[0][2] = a18;
  a2 = a2 * a86;
  a86 = arg[8][41];
  a0 = a0 + a86;
  a0 = a0 * a28;
  a2 = a2 - a0;
  a25 = a36 * a25;
  a5 = a5 * a25;
  a11 = a11 * a25;
  a11 = a4 * a11;
  a5 = a5 + a11;
  a64 = a64 * a59;
  a4 = a4 * a64;
  a5 = a5 + a4;
  a13 = a105 * a13;
  a5 = a5 + a13;
  a105 = a105 * a15;
  a5 = a5 - a105;
  a9 = a9 * a102;
  a5 = a5 + a9;
  a17 = a17 * a102;
  a5 = a5 + a17;
  a5 = a5 - a8;
  a8 = arg[8][39];
  a8 = a8 * a97;
  a5 = a5 + a8;
  a2 = a2 + a5;
  a27 = a27 * a77;
  a66 = a66 * a57;
  a27 = a27 - a66;
  a2 = a2 + a27;
  res[0][3] = a2;
  a2 = arg[8][48];
  a27 = arg[8][50];
  a66 = a27 * a27;
  a57 = arg[8][46];
  a77 = arg[2][4];
  a5 = cd_vcos(a77);
  a8 = a5 * a5;
  a97 = a57 * a8;
  a17 = a66 * a97;
  a2 = a2 + a17;
  a17 = arg[8][51];
  a102 = a17 * a17;
  a97 = a97 * a102;
  a2 = a2 + a97;
  a97 = cd_vsin(a77);
  a9 = a97 * a97;
  a105 = a57 * a9;
  a66 = a66 * a105;
  a2 = a2 + a66;
  a102 = a102 * a105;
  a2 = a2 + a102;
  a102 = arg[8][44];
  a105 = a102 * a102;
  a66 = arg[8][47];
  a105 = a105 * a66;
  a8 = a8 * a105;
  a2 = a2 + a8;
  a9 = a9 * a105;
  a2 = a2 + a9;
  a9 = a5 * a102;
  a105 = arg[8][53];
  a8 = arg[2][5];
  a77 = a77 + a8;
  a8 = cd_vsin(a77);
  a15 = a66 * a8;
  a13 = a105 * a15;
  a4 = a9 * a13;
  a64 = cd_splat(2.0) * a4;
  a2 = a2 - a64;
  a64 = arg[8][52];
  a77 = cd_vcos(a77);
  a59 = a77 * a66;
  a11 = a64 * a59;
  a25 = a9 * a11;
  a0 = cd_splat(2.0) * a25;
  a2 = a2 + a0;
  a0 = a102 * a97;
  a59 = a105 * a59;
  a28 = a0 * a59;
  a86 = cd_splat(2.0) * a28;
  a2 = a2 + a86;
  a15 = a64 * a15;
  a86 = a0 * a15;
  a18 = cd_splat(2.0) * a86;
  a2 = a2 + a18;
  a18 = arg[8][49];
  a23 = a64 * a64;
  a40 = a77 * a77;
  a40 = a40 * a66;
  a51 = a23 * a40;
  a18 = a18 + a51;
  a51 = a105 * a105;
  a40 = a40 * a51;
  a18 = a18 + a40;
  a40 = a8 * a8;
  a40 = a66 * a40;
  a23 = a23 * a40;
  a18 = a18 + a23;
  a51 = a51 * a40;
  a18 = a18 + a51;
  a2 = a2 + a18;
  a51 = arg[8][61];
  a2 = a2 + a51;
  a51 = arg[8][45];
  a40 = a77 * a51;
  a51 = a51 * a8;
  a23 = a9 + a40;
  a67 = a51 * a23;
  a10 = a0 + a51;
  a82 = a10 * a40;
  a67 = a67 - a82;
  a82 = a40 / a67;
  a93 = a19 * a46;
  a32 = a32 - a93;
  a93 = a50 * a41;
  a32 = a32 - a93;
  a93 = arg[3][4];
  a88 = arg[3][5];
  a91 = a93 * a88;
  a91 = cd_splat(2.0) * a91;
  a87 = a40 * a91;
  a84 = a93 * a93;
  a78 = a40 * a84;
  a87 = a87 + a78;
  a78 = a88 * a88;
  a85 = a40 * a78;
  a87 = a87 + a85;
  a85 = a9 * a84;
  a87 = a87 + a85;
  a32 = a32 + a87;
  a82 = a82 * a32;
  a87 = a51 / a67;
  a46 = a41 * a46;
  a30 = a30 + a46;
  a50 = a50 * a19;
  a30 = a30 - a50;
  a50 = a91 * a51;
  a46 = a0 * a84;
  a50 = a50 + a46;
  a84 = a51 * a84;
  a50 = a50 + a84;
  a84 = a51 * a78;
  a50 = a50 + a84;
  a30 = a30 + a50;
  a87 = a87 * a30;
  a82 = a82 + a87;
  a2 = a2 * a82;
  a25 = a25 - a4;
  a25 = a25 + a28;
  a25 = a25 + a86;
  a25 = a25 + a18;
  a86 = a23 / a67;
  a86 = a86 * a32;
  a67 = a10 / a67;
  a67 = a67 * a30;
  a86 = a86 + a67;
  a67 = a25 * a86;
  a2 = a2 - a67;
  a67 = a5 * a17;
  a67 = a67 * a36;
  a67 = a67 * a57;
  a30 = a45 * a57;
  a30 = a27 * a30;
  a5 = a5 * a30;
  a67 = a67 - a5;
  a5 = cd_splat(2.0) * a77;
  a5 = a5 * a64;
  a5 = a5 * a102;
  a5 = a5 * a66;
  a5 = a5 * a97;
  a5 = a5 * a93;
  a5 = a5 * a88;
  a67 = a67 + a5;
  a5 = a77 * a64;
  a5 = a5 * a102;
  a5 = a5 * a66;
  a5 = a5 * a97;
  a5 = a5 * a78;
  a67 = a67 + a5;
  a5 = a77 * a105;
  a30 = a5 * a36;
  a30 = a30 * a66;
  a67 = a67 + a30;
  a27 = a27 * a36;
  a27 = a27 * a57;
  a27 = a27 * a97;
  a67 = a67 + a27;
  a17 = a17 * a45;
  a17 = a17 * a57;
  a17 = a17 * a97;
  a67 = a67 + a17;
  a17 = a64 * a36;
  a17 = a17 * a66;
  a17 = a17 * a8;
  a67 = a67 + a17;
  a17 = a105 * a45;
  a17 = a17 * a66;
  a17 = a17 * a8;
  a67 = a67 + a17;
  a102 = a36 * a102;
  a102 = a102 * a66;
  a102 = a102 * a97;
  a67 = a67 + a102;
  a45 = a45 * a66;
  a102 = a9 * a45;
  a67 = a67 - a102;
  a102 = a91 * a13;
  a102 = a102 * a0;
  a67 = a67 - a102;
  a0 = a13 * a0;
  a0 = a0 * a78;
  a67 = a67 - a0;
  a78 = a9 * a78;
  a0 = a59 * a78;
  a67 = a67 - a0;
  a9 = a9 * a91;
  a91 = a59 * a9;
  a67 = a67 - a91;
  a78 = a15 * a78;
  a67 = a67 - a78;
  a9 = a15 * a9;
  a67 = a67 - a9;
  a9 = a64 * a45;
  a77 = a77 * a9;
  a67 = a67 - a77;
  a9 = arg[8][59];
  a9 = a9 * a93;
  a67 = a67 + a9;
  a2 = a2 + a67;
  a67 = a41 * a38;
  a67 = a67 - a14;
  a67 = a67 * a56;
  a14 = a41 * a63;
  a20 = a20 - a14;
  a20 = a20 * a65;
  a67 = a67 + a20;
  a41 = a41 / a3;
  a41 = a41 - a63;
  a41 = a41 * a47;
  a67 = a67 + a41;
  a69 = a69 + a76;
  a67 = a67 + a69;
  a23 = a23 * a67;
  a69 = a19 * a38;
  a35 = a35 - a69;
  a35 = a35 * a56;
  a63 = a19 * a63;
  a63 = a63 - a58;
  a63 = a63 * a65;
  a35 = a35 + a63;
  a19 = a19 / a3;
  a38 = a38 - a19;
  a38 = a38 * a47;
  a35 = a35 + a38;
  a37 = a37 + a72;
  a35 = a35 + a37;
  a10 = a10 * a35;
  a23 = a23 - a10;
  a2 = a2 + a23;
  res[0][4] = a2;
  a25 = a25 * a82;
  a82 = arg[8][62];
  a18 = a18 + a82;
  a18 = a18 * a86;
  a25 = a25 - a18;
  a36 = a36 * a66;
  a5 = a5 * a36;
  a64 = a64 * a36;
  a64 = a8 * a64;
  a5 = a5 + a64;
  a105 = a105 * a45;
  a8 = a8 * a105;
  a5 = a5 + a8;
  a13 = a46 * a13;
  a5 = a5 + a13;
  a46 = a46 * a11;
  a5 = a5 - a46;
  a59 = a59 * a85;
  a5 = a5 + a59;
  a15 = a15 * a85;
  a5 = a5 + a15;
  a5 = a5 - a77;
  a77 = arg[8][60];
  a77 = a77 * a88;
  a5 = a5 + a77;
  a25 = a25 + a5;
  a40 = a40 * a67;
  a51 = a51 * a35;
  a40 = a40 - a51;
  a25 = a25 + a40;
  res[0][5] = a25;
  a25 = arg[6][0];
  a25 = cd_b2d(a25 != a44);
  a71 = cd_vif0(a25, a71);
  a44 = cd_b2d(a25 == cd_splat(0.0));
  a92 = cd_vif0(a44, a92);
  a71 = a71 + a92;
  res[1][0] = a71;
  a74 = cd_vif0(a25, a74);
  a68 = cd_vif0(a44, a68);
  a74 = a74 + a68;
  res[1][1] = a74;
  a90 = cd_vif0(a25, a90);
  a75 = cd_vif0(a44, a75);
  a90 = a90 + a75;
  res[1][2] = a90;
  a90 = cd_vcos(a52);
  a75 = a90 * a39;
  a74 = cd_vsin(a52);
  a68 = a74 * a42;
  a75 = a75 - a68;
  a75 = a34 + a75;
  res[2][0] = a75;
  a39 = a74 * a39;
  a42 = a90 * a42;
  a39 = a39 + a42;
  a39 = a62 + a39;
  res[2][1] = a39;
  a39 = a90 * a26;
  a42 = a74 * a53;
  a39 = a39 - a42;
  a39 = a34 + a39;
  res[2][2] = a39;
  a26 = a74 * a26;
  a53 = a90 * a53;
  a26 = a26 + a53;
  a26 = a62 + a26;
  res[2][3] = a26;
  a26 = a90 * a55;
  a53 = a74 * a7;
  a26 = a26 - a53;
  a26 = a34 + a26;
  res[2][4] = a26;
  a74 = a74 * a55;
  a90 = a90 * a7;
  a74 = a74 + a90;
  a74 = a62 + a74;
  res[2][5] = a74;
  res[3][0] = a48;
  res[3][1] = a94;
  res[3][2] = a1;
  a81 = cd_vif0(a25, a81);
  a1 = cd_splat(NAN);
  a44 = cd_vif0(a44, a1);
  a81 = a81 + a44;
  res[4][0] = a81;
  a83 = cd_vif0(a25, a83);
  a83 = a83 + a44;
  res[4][1] = a83;
  a25 = cd_vif0(a25, a79);
  a25 = a25 + a44;
  res[4][2] = a25;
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

CASADI_SYMBOL_EXPORT int three_arm_law_oic_lanes(void) { return CD_LANES; }
