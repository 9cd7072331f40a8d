/* coopdyn 0.2.0 generated file: DO NOT EDIT. Control law 'mic' (mic.py, sha256 0a56219d07435a07) for system 'two_arm_weld'. SIMD lanes.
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

void two_arm_weld_law_mic_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105, a106, a107;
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
  a32 = cd_vcos(a2);
  a33 = a31 * a32;
  a30 = a30 + a33;
  a33 = a30 - a0;
  a34 = arg[8][7];
  a25 = a25 * a26;
  a35 = a25 * a19;
  a22 = a22 + a35;
  a35 = arg[3][2];
  a24 = a24 + a35;
  a36 = a24 * a24;
  a26 = a26 * a19;
  a26 = a13 + a26;
  a28 = a28 * a32;
  a28 = a26 + a28;
  a31 = a31 * a29;
  a28 = a28 - a31;
  a31 = a28 - a26;
  a19 = a36 * a31;
  a19 = a22 + a19;
  a19 = a34 * a19;
  a37 = a33 * a19;
  a38 = a28 - a11;
  a25 = a25 * a16;
  a10 = a10 + a25;
  a25 = a30 - a27;
  a16 = a36 * a25;
  a16 = a10 + a16;
  a16 = a34 * a16;
  a39 = a38 * a16;
  a37 = a37 - a39;
  a5 = a5 + a37;
  a37 = arg[8][22];
  a37 = a37 * a9;
  a5 = a5 + a37;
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
  a4 = a38 * a38;
  a37 = a33 * a33;
  a4 = a4 + a37;
  a4 = a34 * a4;
  a7 = a7 + a4;
  a4 = arg[8][10];
  a7 = a7 + a4;
  a37 = arg[8][25];
  a7 = a7 + a37;
  a37 = arg[8][4];
  a39 = a37 * a32;
  a26 = a26 + a39;
  a40 = a26 - a13;
  a41 = a40 - a39;
  a42 = a37 * a29;
  a27 = a27 + a42;
  a0 = a27 - a0;
  a43 = a0 * a41;
  a44 = a27 - a14;
  a11 = a26 - a11;
  a45 = a39 - a11;
  a46 = a44 * a45;
  a43 = a43 + a46;
  a46 = a11 - a40;
  a47 = a42 * a46;
  a43 = a43 + a47;
  a41 = a41 / a43;
  a47 = arg[10][6];
  a48 = arg[10][8];
  a49 = arg[10][2];
  a50 = cd_vsin(a49);
  a51 = arg[8][17];
  a52 = a50 * a51;
  a53 = cd_vcos(a49);
  a54 = arg[8][18];
  a55 = a53 * a54;
  a52 = a52 + a55;
  a55 = a48 * a52;
  a55 = a47 - a55;
  a56 = arg[10][5];
  a57 = a56 * a56;
  a58 = a53 * a51;
  a59 = a50 * a54;
  a58 = a58 - a59;
  a59 = a57 * a58;
  a55 = a55 - a59;
  a59 = arg[9][2];
  a60 = arg[10][3];
  a61 = a56 * a52;
  a61 = a60 - a61;
  a62 = a0 * a9;
  a63 = a44 * a23;
  a62 = a62 + a63;
  a63 = a42 * a35;
  a62 = a62 + a63;
  a61 = a61 + a62;
  a61 = a59 * a61;
  a62 = arg[9][1];
  a63 = arg[10][0];
  a64 = a63 + a58;
  a26 = a64 - a26;
  a26 = a62 * a26;
  a61 = a61 + a26;
  a26 = arg[9][0];
  a61 = a61 / a26;
  a55 = a55 + a61;
  a61 = arg[4][0];
  a65 = a61 / a26;
  a66 = arg[2][8];
  a67 = cd_vsin(a66);
  a68 = a67 * a51;
  a69 = cd_vcos(a66);
  a70 = a69 * a54;
  a68 = a68 + a70;
  a70 = arg[4][2];
  a71 = cd_splat(0.0);
  a72 = arg[9][3];
  a73 = cd_b2d(a71 < a72);
  a72 = cd_vif0(a73, a72);
  a73 = cd_b2d(a73 == cd_splat(0.0));
  a74 = arg[8][63];
  a75 = arg[8][62];
  a76 = a74 / a75;
  a76 = cd_vsqrt(a76);
  a73 = cd_vif0(a73, a76);
  a72 = a72 + a73;
  a72 = a72 * a72;
  a73 = a26 * a72;
  a76 = a70 / a73;
  a77 = a68 * a76;
  a77 = a65 - a77;
  a55 = a55 + a77;
  a36 = a36 * a37;
  a32 = a36 * a32;
  a22 = a22 + a32;
  a22 = a8 - a22;
  a55 = a55 - a22;
  a41 = a41 * a55;
  a22 = a44 - a42;
  a22 = a22 / a43;
  a32 = arg[10][7];
  a37 = a48 * a58;
  a37 = a32 + a37;
  a77 = a57 * a52;
  a37 = a37 - a77;
  a77 = arg[10][4];
  a58 = a56 * a58;
  a58 = a77 + a58;
  a9 = a11 * a9;
  a78 = a40 * a23;
  a9 = a9 + a78;
  a78 = a39 * a35;
  a9 = a9 + a78;
  a58 = a58 - a9;
  a58 = a59 * a58;
  a9 = arg[10][1];
  a52 = a9 + a52;
  a27 = a52 - a27;
  a27 = a62 * a27;
  a58 = a58 + a27;
  a58 = a58 / a26;
  a37 = a37 + a58;
  a58 = arg[4][1];
  a27 = a58 / a26;
  a51 = a69 * a51;
  a54 = a67 * a54;
  a51 = a51 - a54;
  a54 = a51 * a76;
  a54 = a27 + a54;
  a37 = a37 + a54;
  a36 = a36 * a29;
  a10 = a10 + a36;
  a10 = a12 - a10;
  a37 = a37 - a10;
  a22 = a22 * a37;
  a41 = a41 + a22;
  a22 = a42 * a40;
  a10 = a44 * a39;
  a22 = a22 - a10;
  a22 = a22 / a43;
  a10 = a59 * a72;
  a24 = a56 - a24;
  a24 = a10 * a24;
  a72 = a62 * a72;
  a36 = arg[8][28];
  a36 = a49 + a36;
  a36 = a36 - a2;
  a36 = a72 * a36;
  a24 = a24 + a36;
  a24 = a24 / a73;
  a24 = a48 + a24;
  a24 = a24 + a76;
  a22 = a22 * a24;
  a41 = a41 + a22;
  a7 = a7 * a41;
  a15 = a15 * a18;
  a20 = a20 * a17;
  a15 = a15 + a20;
  a15 = a21 * a15;
  a15 = a15 + a1;
  a28 = a28 - a13;
  a13 = a38 * a28;
  a30 = a30 - a14;
  a14 = a33 * a30;
  a13 = a13 + a14;
  a13 = a34 * a13;
  a15 = a15 + a13;
  a15 = a15 + a4;
  a45 = a45 / a43;
  a45 = a45 * a55;
  a13 = a42 - a0;
  a13 = a13 / a43;
  a13 = a13 * a37;
  a45 = a45 + a13;
  a13 = a0 * a39;
  a14 = a42 * a11;
  a13 = a13 - a14;
  a13 = a13 / a43;
  a13 = a13 * a24;
  a45 = a45 + a13;
  a13 = a15 * a45;
  a7 = a7 + a13;
  a38 = a38 * a31;
  a33 = a33 * a25;
  a38 = a38 + a33;
  a38 = a34 * a38;
  a38 = a38 + a4;
  a46 = a46 / a43;
  a46 = a46 * a55;
  a55 = a0 - a44;
  a55 = a55 / a43;
  a55 = a55 * a37;
  a46 = a46 + a55;
  a55 = a44 * a11;
  a37 = a0 * a40;
  a55 = a55 - a37;
  a55 = a55 / a43;
  a55 = a55 * a24;
  a46 = a46 + a55;
  a55 = a38 * a46;
  a7 = a7 + a55;
  a5 = a5 - a7;
  a7 = arg[8][48];
  a55 = a67 * a7;
  a24 = arg[8][49];
  a43 = a69 * a24;
  a55 = a55 + a43;
  a43 = a68 + a55;
  a37 = cd_splat(2.0);
  a43 = a43 / a37;
  a33 = a68 * a68;
  a13 = a51 * a51;
  a33 = a33 + a13;
  a13 = cd_splat(1.0);
  a14 = a33 + a13;
  a20 = a55 * a55;
  a14 = a14 + a20;
  a69 = a69 * a7;
  a67 = a67 * a24;
  a69 = a69 - a67;
  a67 = a69 * a69;
  a14 = a14 + a67;
  a14 = a14 + a13;
  a22 = a43 * a43;
  a22 = cd_splat(2.0) * a22;
  a36 = a51 + a69;
  a36 = a36 / a37;
  a37 = a36 * a36;
  a37 = cd_splat(2.0) * a37;
  a22 = a22 + a37;
  a14 = a14 - a22;
  a37 = a43 / a14;
  a2 = a51 * a37;
  a29 = a36 * a37;
  a2 = a2 - a29;
  a54 = arg[3][6];
  a54 = a60 - a54;
  a54 = a59 * a54;
  a78 = arg[2][6];
  a78 = a63 - a78;
  a78 = a62 * a78;
  a54 = a54 + a78;
  a54 = a54 + a61;
  a54 = a54 / a26;
  a54 = a47 + a54;
  a54 = a75 * a54;
  a78 = a75 * a8;
  a54 = a54 - a78;
  a54 = a54 - a61;
  a2 = a2 * a54;
  a61 = cd_splat(0.5);
  a78 = a36 / a14;
  a79 = a36 * a78;
  a79 = a61 + a79;
  a80 = a51 * a78;
  a80 = a79 - a80;
  a81 = arg[3][7];
  a81 = a77 - a81;
  a81 = a59 * a81;
  a82 = arg[2][7];
  a82 = a9 - a82;
  a82 = a62 * a82;
  a81 = a81 + a82;
  a81 = a81 + a58;
  a81 = a81 / a26;
  a81 = a32 + a81;
  a81 = a75 * a81;
  a75 = a75 * a12;
  a81 = a81 - a75;
  a81 = a81 - a58;
  a80 = a80 * a81;
  a2 = a2 + a80;
  a80 = a51 / a14;
  a80 = a80 - a78;
  a58 = arg[3][8];
  a58 = a56 - a58;
  a58 = a10 * a58;
  a66 = a49 - a66;
  a66 = a72 * a66;
  a58 = a58 + a66;
  a58 = a58 + a70;
  a58 = a58 / a73;
  a58 = a48 + a58;
  a74 = a74 * a58;
  a74 = a74 - a70;
  a80 = a80 * a74;
  a2 = a2 + a80;
  a33 = a33 + a20;
  a33 = a33 + a67;
  a33 = a33 - a22;
  a36 = a36 / a33;
  a22 = a51 / a33;
  a22 = a36 - a22;
  a67 = arg[11][3];
  a20 = arg[11][1];
  a80 = cd_b2d(a71 < a20);
  a70 = arg[0][0];
  a58 = arg[11][0];
  a66 = a70 - a58;
  a66 = a66 / a20;
  a66 = cd_vfmax(a66, a71);
  a66 = cd_vfmin(a66, a13);
  a66 = cd_vif0(a80, a66);
  a80 = cd_b2d(a80 == cd_splat(0.0));
  a70 = cd_b2d(a70 < a58);
  a70 = cd_b2d(a70 == cd_splat(0.0));
  a70 = cd_vif0(a70, a13);
  a80 = cd_vif0(a80, a70);
  a66 = a66 + a80;
  a80 = arg[11][6];
  a80 = a80 - a67;
  a80 = a66 * a80;
  a67 = a67 + a80;
  a80 = arg[9][4];
  a70 = a68 / a33;
  a58 = a43 / a33;
  a70 = a70 - a58;
  a20 = a55 / a33;
  a20 = a20 - a58;
  a51 = a69 - a51;
  a58 = a51 * a51;
  a75 = a55 - a68;
  a82 = a75 * a75;
  a58 = a58 + a82;
  a58 = cd_vsqrt(a58);
  a51 = a51 / a58;
  a82 = a20 * a51;
  a83 = a70 * a51;
  a75 = a75 / a58;
  a58 = a22 * a75;
  a83 = a83 + a58;
  a82 = a82 - a83;
  a33 = a69 / a33;
  a36 = a36 - a33;
  a33 = a36 * a75;
  a82 = a82 + a33;
  a33 = a51 * a51;
  a83 = a75 * a75;
  a58 = a33 + a83;
  a58 = a58 + a33;
  a58 = a58 + a83;
  a82 = a82 / a58;
  a83 = a82 * a51;
  a33 = a70 + a83;
  a84 = a70 * a70;
  a85 = a22 * a22;
  a84 = a84 + a85;
  a85 = a84 + a13;
  a86 = a20 * a20;
  a85 = a85 + a86;
  a87 = a36 * a36;
  a85 = a85 + a87;
  a88 = a82 * a82;
  a88 = a88 * a58;
  a85 = a85 - a88;
  a89 = a33 / a85;
  a84 = a84 + a86;
  a84 = a84 + a87;
  a87 = a84 - a88;
  a87 = a87 / a85;
  a33 = a87 * a33;
  a33 = a33 - a83;
  a33 = a70 - a33;
  a84 = a84 + a13;
  a13 = a87 * a87;
  a13 = a13 * a85;
  a88 = a88 + a13;
  a84 = a84 - a88;
  a33 = a33 / a84;
  a88 = a87 * a33;
  a89 = a89 - a88;
  a88 = arg[5][0];
  a13 = a89 * a88;
  a86 = a82 * a75;
  a90 = a22 + a86;
  a91 = a90 / a85;
  a90 = a87 * a90;
  a90 = a90 - a86;
  a90 = a22 - a90;
  a90 = a90 / a84;
  a92 = a87 * a90;
  a91 = a91 - a92;
  a92 = arg[5][1];
  a93 = a91 * a92;
  a13 = a13 + a93;
  a93 = cd_splat(1.0) / a85;
  a94 = a87 / a84;
  a95 = a87 * a94;
  a93 = a93 + a95;
  a95 = arg[5][2];
  a96 = a93 * a95;
  a13 = a13 + a96;
  a96 = a20 - a83;
  a97 = a96 / a85;
  a96 = a87 * a96;
  a83 = a83 + a96;
  a83 = a20 - a83;
  a83 = a83 / a84;
  a96 = a87 * a83;
  a97 = a97 - a96;
  a96 = arg[5][3];
  a98 = a97 * a96;
  a13 = a13 + a98;
  a98 = a36 - a86;
  a85 = a98 / a85;
  a98 = a87 * a98;
  a86 = a86 + a98;
  a86 = a36 - a86;
  a86 = a86 / a84;
  a87 = a87 * a86;
  a85 = a85 - a87;
  a87 = arg[5][4];
  a98 = a85 * a87;
  a13 = a13 + a98;
  a98 = arg[5][5];
  a99 = a94 * a98;
  a13 = a13 - a99;
  a99 = a67 - a13;
  a100 = a80 * a99;
  a100 = a67 + a100;
  a101 = arg[9][5];
  a102 = arg[7][1];
  a103 = arg[1][0];
  a99 = a99 * a103;
  a99 = a102 + a99;
  a104 = a101 * a99;
  a100 = a100 + a104;
  a104 = a22 * a100;
  a105 = arg[11][2];
  a106 = arg[11][5];
  a106 = a106 - a105;
  a106 = a66 * a106;
  a105 = a105 + a106;
  a106 = a51 / a58;
  a97 = a82 * a97;
  a107 = a82 * a83;
  a97 = a97 + a107;
  a97 = a106 - a97;
  a97 = a97 * a96;
  a89 = a82 * a89;
  a107 = a82 * a33;
  a89 = a89 + a107;
  a106 = a106 + a89;
  a106 = a106 * a88;
  a58 = a75 / a58;
  a91 = a82 * a91;
  a89 = a82 * a90;
  a91 = a91 + a89;
  a91 = a58 + a91;
  a91 = a91 * a92;
  a106 = a106 + a91;
  a93 = a82 * a93;
  a91 = a82 * a94;
  a93 = a93 - a91;
  a93 = a93 * a95;
  a106 = a106 + a93;
  a97 = a97 - a106;
  a85 = a82 * a85;
  a106 = a82 * a86;
  a85 = a85 + a106;
  a58 = a58 - a85;
  a58 = a58 * a87;
  a97 = a97 + a58;
  a82 = a82 / a84;
  a82 = a82 - a91;
  a82 = a82 * a98;
  a97 = a97 - a82;
  a82 = a105 - a97;
  a91 = a80 * a82;
  a91 = a105 + a91;
  a58 = arg[7][0];
  a82 = a82 * a103;
  a82 = a58 + a82;
  a85 = a101 * a82;
  a91 = a91 + a85;
  a75 = a75 * a91;
  a104 = a104 - a75;
  a85 = arg[11][4];
  a106 = arg[11][7];
  a106 = a106 - a85;
  a66 = a66 * a106;
  a85 = a85 + a66;
  a33 = a33 * a88;
  a90 = a90 * a92;
  a33 = a33 + a90;
  a94 = a94 * a95;
  a33 = a33 - a94;
  a83 = a83 * a96;
  a33 = a33 + a83;
  a86 = a86 * a87;
  a33 = a33 + a86;
  a98 = a98 / a84;
  a33 = a33 + a98;
  a98 = a85 - a33;
  a80 = a80 * a98;
  a80 = a85 + a80;
  a84 = arg[7][2];
  a98 = a98 * a103;
  a98 = a84 + a98;
  a101 = a101 * a98;
  a80 = a80 + a101;
  a22 = a22 * a80;
  a104 = a104 + a22;
  a2 = a2 + a104;
  a11 = a11 * a2;
  a104 = a43 * a37;
  a61 = a61 + a104;
  a104 = a68 * a37;
  a104 = a61 - a104;
  a104 = a104 * a54;
  a22 = a68 * a78;
  a43 = a43 * a78;
  a22 = a22 - a43;
  a22 = a22 * a81;
  a104 = a104 + a22;
  a68 = a68 / a14;
  a68 = a37 - a68;
  a68 = a68 * a74;
  a104 = a104 + a68;
  a68 = a70 * a100;
  a51 = a51 * a91;
  a68 = a68 - a51;
  a70 = a70 * a80;
  a68 = a68 + a70;
  a104 = a104 + a68;
  a0 = a0 * a104;
  a11 = a11 - a0;
  a0 = a37 * a54;
  a68 = a78 * a81;
  a0 = a0 - a68;
  a68 = a74 / a14;
  a0 = a0 + a68;
  a68 = a0 + a100;
  a11 = a11 + a68;
  a5 = a5 + a11;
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
  a15 = a15 * a41;
  a18 = a18 * a18;
  a17 = a17 * a17;
  a18 = a18 + a17;
  a21 = a21 * a18;
  a21 = a21 + a1;
  a1 = a28 * a28;
  a18 = a30 * a30;
  a1 = a1 + a18;
  a1 = a34 * a1;
  a21 = a21 + a1;
  a21 = a21 + a4;
  a1 = arg[8][26];
  a21 = a21 + a1;
  a21 = a21 * a45;
  a15 = a15 + a21;
  a28 = a28 * a31;
  a30 = a30 * a25;
  a28 = a28 + a30;
  a28 = a34 * a28;
  a28 = a28 + a4;
  a30 = a28 * a46;
  a15 = a15 + a30;
  a6 = a6 - a15;
  a40 = a40 * a2;
  a44 = a44 * a104;
  a40 = a40 - a44;
  a40 = a40 + a68;
  a6 = a6 + a40;
  res[0][1] = a6;
  a19 = a25 * a19;
  a16 = a31 * a16;
  a19 = a19 - a16;
  a16 = arg[8][24];
  a16 = a16 * a35;
  a19 = a19 + a16;
  a38 = a38 * a41;
  a28 = a28 * a45;
  a38 = a38 + a28;
  a31 = a31 * a31;
  a25 = a25 * a25;
  a31 = a31 + a25;
  a34 = a34 * a31;
  a34 = a34 + a4;
  a4 = arg[8][27];
  a34 = a34 + a4;
  a34 = a34 * a46;
  a38 = a38 + a34;
  a19 = a19 - a38;
  a39 = a39 * a2;
  a42 = a42 * a104;
  a39 = a39 - a42;
  a39 = a39 + a68;
  a19 = a19 + a39;
  res[0][2] = a19;
  a19 = arg[8][32];
  a39 = arg[8][42];
  a68 = arg[2][3];
  a42 = cd_vsin(a68);
  a104 = a39 * a42;
  a104 = a19 + a104;
  a2 = arg[8][43];
  a38 = cd_vcos(a68);
  a34 = a2 * a38;
  a104 = a104 + a34;
  a104 = a104 - a19;
  a34 = arg[8][36];
  a46 = arg[3][3];
  a4 = a46 * a46;
  a31 = arg[8][31];
  a39 = a39 * a38;
  a39 = a31 + a39;
  a2 = a2 * a42;
  a39 = a39 - a2;
  a39 = a39 - a31;
  a2 = a4 * a39;
  a2 = a8 + a2;
  a2 = a34 * a2;
  a2 = a104 * a2;
  a25 = a4 * a104;
  a25 = a12 + a25;
  a25 = a34 * a25;
  a25 = a39 * a25;
  a2 = a2 - a25;
  a25 = arg[8][33];
  a28 = a25 * a42;
  a28 = a19 + a28;
  a45 = arg[8][44];
  a41 = arg[2][4];
  a68 = a68 + a41;
  a41 = cd_vsin(a68);
  a16 = a45 * a41;
  a16 = a28 + a16;
  a35 = arg[8][45];
  a6 = cd_vcos(a68);
  a40 = a35 * a6;
  a16 = a16 + a40;
  a40 = a16 - a19;
  a44 = arg[8][37];
  a4 = a4 * a25;
  a15 = a4 * a38;
  a15 = a8 + a15;
  a30 = arg[3][4];
  a21 = a46 + a30;
  a1 = a21 * a21;
  a25 = a25 * a38;
  a25 = a31 + a25;
  a45 = a45 * a6;
  a45 = a25 + a45;
  a35 = a35 * a41;
  a45 = a45 - a35;
  a35 = a45 - a25;
  a38 = a1 * a35;
  a38 = a15 + a38;
  a38 = a44 * a38;
  a18 = a40 * a38;
  a45 = a45 - a31;
  a4 = a4 * a42;
  a4 = a12 + a4;
  a16 = a16 - a28;
  a42 = a1 * a16;
  a42 = a4 + a42;
  a42 = a44 * a42;
  a17 = a45 * a42;
  a18 = a18 - a17;
  a2 = a2 + a18;
  a18 = arg[8][34];
  a17 = a18 * a41;
  a17 = a28 + a17;
  a3 = arg[8][46];
  a23 = arg[2][5];
  a68 = a68 + a23;
  a23 = cd_vsin(a68);
  a5 = a3 * a23;
  a5 = a17 + a5;
  a11 = arg[8][47];
  a70 = cd_vcos(a68);
  a91 = a11 * a70;
  a5 = a5 + a91;
  a91 = a5 - a19;
  a22 = arg[8][38];
  a1 = a1 * a18;
  a101 = a1 * a6;
  a15 = a15 + a101;
  a101 = arg[3][5];
  a21 = a21 + a101;
  a103 = a21 * a21;
  a18 = a18 * a6;
  a18 = a25 + a18;
  a3 = a3 * a70;
  a3 = a18 + a3;
  a11 = a11 * a23;
  a3 = a3 - a11;
  a11 = a3 - a18;
  a6 = a103 * a11;
  a6 = a15 + a6;
  a6 = a22 * a6;
  a86 = a91 * a6;
  a87 = a3 - a31;
  a1 = a1 * a41;
  a4 = a4 + a1;
  a1 = a5 - a17;
  a41 = a103 * a1;
  a41 = a4 + a41;
  a41 = a22 * a41;
  a83 = a87 * a41;
  a86 = a86 - a83;
  a2 = a2 + a86;
  a86 = arg[8][53];
  a86 = a86 * a46;
  a2 = a2 + a86;
  a39 = a39 * a39;
  a104 = a104 * a104;
  a39 = a39 + a104;
  a34 = a34 * a39;
  a39 = arg[8][39];
  a34 = a34 + a39;
  a39 = a45 * a45;
  a104 = a40 * a40;
  a39 = a39 + a104;
  a39 = a44 * a39;
  a34 = a34 + a39;
  a39 = arg[8][40];
  a34 = a34 + a39;
  a104 = a87 * a87;
  a86 = a91 * a91;
  a104 = a104 + a86;
  a104 = a22 * a104;
  a34 = a34 + a104;
  a104 = arg[8][41];
  a34 = a34 + a104;
  a86 = arg[8][56];
  a34 = a34 + a86;
  a86 = arg[8][35];
  a83 = a86 * a70;
  a18 = a18 + a83;
  a96 = a18 - a25;
  a94 = a96 - a83;
  a95 = a86 * a23;
  a17 = a17 + a95;
  a19 = a17 - a19;
  a90 = a19 * a94;
  a92 = a17 - a28;
  a31 = a18 - a31;
  a88 = a83 - a31;
  a66 = a92 * a88;
  a90 = a90 + a66;
  a66 = a31 - a96;
  a106 = a95 * a66;
  a90 = a90 + a106;
  a94 = a94 / a90;
  a106 = a50 * a7;
  a93 = a53 * a24;
  a106 = a106 + a93;
  a93 = a48 * a106;
  a93 = a47 - a93;
  a53 = a53 * a7;
  a50 = a50 * a24;
  a53 = a53 - a50;
  a50 = a57 * a53;
  a93 = a93 - a50;
  a50 = a56 * a106;
  a50 = a60 - a50;
  a24 = a19 * a46;
  a7 = a92 * a30;
  a24 = a24 + a7;
  a7 = a95 * a101;
  a24 = a24 + a7;
  a50 = a50 + a24;
  a50 = a59 * a50;
  a24 = a63 + a53;
  a18 = a24 - a18;
  a18 = a62 * a18;
  a50 = a50 + a18;
  a50 = a50 / a26;
  a93 = a93 + a50;
  a50 = a55 * a76;
  a65 = a65 - a50;
  a93 = a93 + a65;
  a103 = a103 * a86;
  a70 = a103 * a70;
  a15 = a15 + a70;
  a8 = a8 - a15;
  a93 = a93 - a8;
  a94 = a94 * a93;
  a8 = a92 - a95;
  a8 = a8 / a90;
  a15 = a48 * a53;
  a15 = a32 + a15;
  a57 = a57 * a106;
  a15 = a15 - a57;
  a53 = a56 * a53;
  a53 = a77 + a53;
  a46 = a31 * a46;
  a57 = a96 * a30;
  a46 = a46 + a57;
  a57 = a83 * a101;
  a46 = a46 + a57;
  a53 = a53 - a46;
  a59 = a59 * a53;
  a106 = a9 + a106;
  a17 = a106 - a17;
  a62 = a62 * a17;
  a59 = a59 + a62;
  a59 = a59 / a26;
  a15 = a15 + a59;
  a59 = a69 * a76;
  a27 = a27 + a59;
  a15 = a15 + a27;
  a103 = a103 * a23;
  a4 = a4 + a103;
  a12 = a12 - a4;
  a15 = a15 - a12;
  a8 = a8 * a15;
  a94 = a94 + a8;
  a8 = a95 * a96;
  a12 = a92 * a83;
  a8 = a8 - a12;
  a8 = a8 / a90;
  a21 = a56 - a21;
  a10 = a10 * a21;
  a21 = arg[8][59];
  a21 = a49 + a21;
  a21 = a21 - a68;
  a72 = a72 * a21;
  a10 = a10 + a72;
  a10 = a10 / a73;
  a10 = a48 + a10;
  a10 = a10 + a76;
  a8 = a8 * a10;
  a94 = a94 + a8;
  a34 = a34 * a94;
  a45 = a45 * a35;
  a40 = a40 * a16;
  a45 = a45 + a40;
  a45 = a44 * a45;
  a45 = a45 + a39;
  a3 = a3 - a25;
  a25 = a87 * a3;
  a5 = a5 - a28;
  a28 = a91 * a5;
  a25 = a25 + a28;
  a25 = a22 * a25;
  a45 = a45 + a25;
  a45 = a45 + a104;
  a88 = a88 / a90;
  a88 = a88 * a93;
  a25 = a95 - a19;
  a25 = a25 / a90;
  a25 = a25 * a15;
  a88 = a88 + a25;
  a25 = a19 * a83;
  a28 = a95 * a31;
  a25 = a25 - a28;
  a25 = a25 / a90;
  a25 = a25 * a10;
  a88 = a88 + a25;
  a25 = a45 * a88;
  a34 = a34 + a25;
  a87 = a87 * a11;
  a91 = a91 * a1;
  a87 = a87 + a91;
  a87 = a22 * a87;
  a87 = a87 + a104;
  a66 = a66 / a90;
  a66 = a66 * a93;
  a93 = a19 - a92;
  a93 = a93 / a90;
  a93 = a93 * a15;
  a66 = a66 + a93;
  a93 = a92 * a31;
  a15 = a19 * a96;
  a93 = a93 - a15;
  a93 = a93 / a90;
  a93 = a93 * a10;
  a66 = a66 + a93;
  a93 = a87 * a66;
  a34 = a34 + a93;
  a2 = a2 - a34;
  a34 = a69 * a37;
  a34 = a34 - a29;
  a34 = a34 * a54;
  a29 = a69 * a78;
  a79 = a79 - a29;
  a79 = a79 * a81;
  a34 = a34 + a79;
  a69 = a69 / a14;
  a69 = a69 - a78;
  a69 = a69 * a74;
  a34 = a34 + a69;
  a69 = a36 * a100;
  a75 = a75 + a69;
  a36 = a36 * a80;
  a75 = a75 + a36;
  a34 = a34 + a75;
  a31 = a31 * a34;
  a75 = a55 * a37;
  a61 = a61 - a75;
  a61 = a61 * a54;
  a78 = a55 * a78;
  a78 = a78 - a43;
  a78 = a78 * a81;
  a61 = a61 + a78;
  a55 = a55 / a14;
  a37 = a37 - a55;
  a37 = a37 * a74;
  a61 = a61 + a37;
  a100 = a20 * a100;
  a51 = a51 + a100;
  a20 = a20 * a80;
  a51 = a51 + a20;
  a61 = a61 + a51;
  a19 = a19 * a61;
  a31 = a31 - a19;
  a0 = a0 + a80;
  a31 = a31 + a0;
  a2 = a2 + a31;
  res[0][3] = a2;
  a38 = a16 * a38;
  a42 = a35 * a42;
  a38 = a38 - a42;
  a42 = a5 * a6;
  a2 = a3 * a41;
  a42 = a42 - a2;
  a38 = a38 + a42;
  a42 = arg[8][54];
  a42 = a42 * a30;
  a38 = a38 + a42;
  a45 = a45 * a94;
  a35 = a35 * a35;
  a16 = a16 * a16;
  a35 = a35 + a16;
  a44 = a44 * a35;
  a44 = a44 + a39;
  a39 = a3 * a3;
  a35 = a5 * a5;
  a39 = a39 + a35;
  a39 = a22 * a39;
  a44 = a44 + a39;
  a44 = a44 + a104;
  a39 = arg[8][57];
  a44 = a44 + a39;
  a44 = a44 * a88;
  a45 = a45 + a44;
  a3 = a3 * a11;
  a5 = a5 * a1;
  a3 = a3 + a5;
  a3 = a22 * a3;
  a3 = a3 + a104;
  a5 = a3 * a66;
  a45 = a45 + a5;
  a38 = a38 - a45;
  a96 = a96 * a34;
  a92 = a92 * a61;
  a96 = a96 - a92;
  a96 = a96 + a0;
  a38 = a38 + a96;
  res[0][4] = a38;
  a6 = a1 * a6;
  a41 = a11 * a41;
  a6 = a6 - a41;
  a41 = arg[8][55];
  a41 = a41 * a101;
  a6 = a6 + a41;
  a87 = a87 * a94;
  a3 = a3 * a88;
  a87 = a87 + a3;
  a11 = a11 * a11;
  a1 = a1 * a1;
  a11 = a11 + a1;
  a22 = a22 * a11;
  a22 = a22 + a104;
  a104 = arg[8][58];
  a22 = a22 + a104;
  a22 = a22 * a66;
  a87 = a87 + a22;
  a6 = a6 - a87;
  a83 = a83 * a34;
  a95 = a95 * a61;
  a83 = a83 - a95;
  a83 = a83 + a0;
  a6 = a6 + a83;
  res[0][5] = a6;
  a6 = arg[6][0];
  a6 = cd_b2d(a6 != a71);
  a82 = cd_vif0(a6, a82);
  a71 = cd_b2d(a6 == cd_splat(0.0));
  a58 = cd_vif0(a71, a58);
  a82 = a82 + a58;
  res[1][0] = a82;
  a99 = cd_vif0(a6, a99);
  a102 = cd_vif0(a71, a102);
  a99 = a99 + a102;
  res[1][1] = a99;
  a98 = cd_vif0(a6, a98);
  a84 = cd_vif0(a71, a84);
  a98 = a98 + a84;
  res[1][2] = a98;
  res[2][0] = a64;
  res[2][1] = a52;
  res[2][2] = a24;
  res[2][3] = a106;
  res[3][0] = a105;
  res[3][1] = a67;
  res[3][2] = a85;
  a97 = cd_vif0(a6, a97);
  a85 = cd_splat(NAN);
  a71 = cd_vif0(a71, a85);
  a97 = a97 + a71;
  res[4][0] = a97;
  a13 = cd_vif0(a6, a13);
  a13 = a13 + a71;
  res[4][1] = a13;
  a6 = cd_vif0(a6, a33);
  a6 = a6 + a71;
  res[4][2] = a6;
  res[5][0] = a63;
  res[5][1] = a9;
  res[5][2] = a49;
  res[5][3] = a60;
  res[5][4] = a77;
  res[5][5] = a56;
  res[5][6] = a47;
  res[5][7] = a32;
  res[5][8] = a48;
}

CASADI_SYMBOL_EXPORT int two_arm_weld_law_mic_lanes(void) { return CD_LANES; }
