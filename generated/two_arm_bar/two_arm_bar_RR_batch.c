/* coopdyn generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps RR.
 * inputs hash 35c06d6b62685bf5; `make generate` rebuilds it from derive/ and the system file. */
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

static void two_arm_bar_RR_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25;
  a0 = arg[2][2];
  a1 = arg[2][3];
  a2 = arg[0][0];
  a3 = arg[0][2];
  a4 = cd_vcos(a3);
  a5 = arg[2][12];
  a6 = a4 * a5;
  a7 = cd_vsin(a3);
  a8 = arg[2][13];
  a9 = a7 * a8;
  a6 = a6 - a9;
  a9 = a2 + a6;
  a10 = arg[2][0];
  a9 = a9 - a10;
  a10 = a9 * a9;
  a11 = arg[0][1];
  a5 = a7 * a5;
  a8 = a4 * a8;
  a5 = a5 + a8;
  a8 = a11 + a5;
  a12 = arg[2][1];
  a8 = a8 - a12;
  a12 = a8 * a8;
  a10 = a10 + a12;
  a12 = a0 * a0;
  a12 = a10 - a12;
  a13 = a1 * a1;
  a12 = a12 - a13;
  a13 = cd_splat(2.0) * a0;
  a13 = a13 * a1;
  a12 = a12 / a13;
  a13 = a1 * a12;
  a13 = a0 + a13;
  a14 = a13 * a8;
  a15 = arg[2][16];
  a16 = cd_splat(1.0);
  a17 = a12 * a12;
  a17 = a16 - a17;
  a17 = cd_vsqrt(a17);
  a15 = a15 * a17;
  a1 = a1 * a15;
  a17 = a1 * a9;
  a14 = a14 - a17;
  a14 = a14 / a10;
  a13 = a13 * a9;
  a1 = a1 * a8;
  a13 = a13 + a1;
  a13 = a13 / a10;
  a10 = cd_vatan2(a14, a13);
  a1 = cd_splat(6.283185307179586);
  a17 = arg[1][0];
  a17 = a10 - a17;
  a18 = cd_splat(3.141592653589793);
  a17 = a17 + a18;
  a17 = a17 / a1;
  a17 = cd_vfloor(a17);
  a17 = a1 * a17;
  a10 = a10 - a17;
  res[0][0] = a10;
  a12 = cd_vatan2(a15, a12);
  a10 = arg[1][1];
  a10 = a12 - a10;
  a10 = a10 + a18;
  a10 = a10 / a1;
  a10 = cd_vfloor(a10);
  a10 = a1 * a10;
  a12 = a12 - a10;
  res[0][1] = a12;
  a12 = arg[2][19];
  a10 = arg[2][20];
  a17 = arg[2][29];
  a19 = a4 * a17;
  a20 = arg[2][30];
  a21 = a7 * a20;
  a19 = a19 - a21;
  a21 = a2 + a19;
  a22 = arg[2][17];
  a21 = a21 - a22;
  a22 = a21 * a21;
  a7 = a7 * a17;
  a4 = a4 * a20;
  a7 = a7 + a4;
  a4 = a11 + a7;
  a20 = arg[2][18];
  a4 = a4 - a20;
  a20 = a4 * a4;
  a22 = a22 + a20;
  a20 = a12 * a12;
  a20 = a22 - a20;
  a17 = a10 * a10;
  a20 = a20 - a17;
  a17 = cd_splat(2.0) * a12;
  a17 = a17 * a10;
  a20 = a20 / a17;
  a17 = a10 * a20;
  a17 = a12 + a17;
  a23 = a17 * a4;
  a24 = arg[2][33];
  a25 = a20 * a20;
  a16 = a16 - a25;
  a16 = cd_vsqrt(a16);
  a24 = a24 * a16;
  a10 = a10 * a24;
  a16 = a10 * a21;
  a23 = a23 - a16;
  a23 = a23 / a22;
  a17 = a17 * a21;
  a10 = a10 * a4;
  a17 = a17 + a10;
  a17 = a17 / a22;
  a22 = cd_vatan2(a23, a17);
  a10 = arg[1][2];
  a10 = a22 - a10;
  a10 = a10 + a18;
  a10 = a10 / a1;
  a10 = cd_vfloor(a10);
  a10 = a1 * a10;
  a22 = a22 - a10;
  res[0][2] = a22;
  a20 = cd_vatan2(a24, a20);
  a22 = arg[1][3];
  a22 = a20 - a22;
  a22 = a22 + a18;
  a22 = a22 / a1;
  a22 = cd_vfloor(a22);
  a1 = a1 * a22;
  a20 = a20 - a1;
  res[0][3] = a20;
  res[0][4] = a2;
  res[0][5] = a11;
  res[0][6] = a3;
  a13 = a0 * a13;
  a13 = a9 - a13;
  a0 = a0 * a14;
  a0 = a8 - a0;
  a14 = a0 * a9;
  a3 = a8 * a13;
  a14 = a14 - a3;
  a13 = a13 / a14;
  a3 = arg[0][3];
  a11 = arg[0][5];
  a5 = a11 * a5;
  a5 = a3 - a5;
  a13 = a13 * a5;
  a0 = a0 / a14;
  a2 = arg[0][4];
  a6 = a11 * a6;
  a6 = a2 + a6;
  a0 = a0 * a6;
  a13 = a13 + a0;
  res[1][0] = a13;
  a9 = a9 / a14;
  a9 = a9 * a5;
  a8 = a8 / a14;
  a8 = a8 * a6;
  a9 = a9 + a8;
  a9 = -a9;
  res[1][1] = a9;
  a17 = a12 * a17;
  a17 = a21 - a17;
  a12 = a12 * a23;
  a12 = a4 - a12;
  a23 = a12 * a21;
  a9 = a4 * a17;
  a23 = a23 - a9;
  a17 = a17 / a23;
  a7 = a11 * a7;
  a7 = a3 - a7;
  a17 = a17 * a7;
  a12 = a12 / a23;
  a19 = a11 * a19;
  a19 = a2 + a19;
  a12 = a12 * a19;
  a17 = a17 + a12;
  res[1][2] = a17;
  a21 = a21 / a23;
  a21 = a21 * a7;
  a4 = a4 / a23;
  a4 = a4 * a19;
  a21 = a21 + a4;
  a21 = -a21;
  res[1][3] = a21;
  res[1][4] = a3;
  res[1][5] = a2;
  res[1][6] = a11;
  res[2][0] = a15;
  res[2][1] = a24;
}
static void two_arm_bar_RR_cstep_v(const cdv* const* arg, cdv* const* res)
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
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][3];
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
  a23 = arg[0][5];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][4];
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
  a27 = arg[3][34];
  a28 = arg[3][36];
  a29 = a27 * a28;
  a26 = a26 + a29;
  a30 = arg[3][12];
  a31 = a9 * a30;
  a32 = arg[3][13];
  a33 = a12 * a32;
  a31 = a31 - a33;
  a33 = a0 + a31;
  a34 = arg[3][0];
  a33 = a33 - a34;
  a35 = arg[3][2];
  a36 = arg[3][3];
  a37 = a33 * a33;
  a38 = a12 * a30;
  a39 = a9 * a32;
  a38 = a38 + a39;
  a39 = a17 + a38;
  a40 = arg[3][1];
  a39 = a39 - a40;
  a41 = a39 * a39;
  a37 = a37 + a41;
  a41 = a35 * a35;
  a42 = a37 - a41;
  a43 = a36 * a36;
  a42 = a42 - a43;
  a44 = cd_splat(2.0) * a35;
  a44 = a44 * a36;
  a42 = a42 / a44;
  a45 = a36 * a42;
  a45 = a35 + a45;
  a46 = a45 * a33;
  a47 = arg[3][16];
  a48 = cd_splat(1.0);
  a42 = a42 * a42;
  a42 = a48 - a42;
  a42 = cd_vsqrt(a42);
  a42 = a47 * a42;
  a42 = a36 * a42;
  a49 = a42 * a39;
  a46 = a46 + a49;
  a46 = a46 / a37;
  a49 = a35 * a46;
  a49 = a33 - a49;
  a45 = a45 * a39;
  a42 = a42 * a33;
  a45 = a45 - a42;
  a45 = a45 / a37;
  a37 = a35 * a45;
  a42 = a39 - a37;
  a50 = a42 * a33;
  a51 = a39 * a49;
  a50 = a50 - a51;
  a51 = a49 / a50;
  a52 = arg[1][0];
  a53 = arg[3][9];
  a54 = a46 * a53;
  a54 = a54 * a28;
  a55 = arg[3][4];
  a54 = a54 * a55;
  a56 = arg[3][8];
  a57 = arg[3][37];
  a58 = a57 * a55;
  a58 = a56 * a58;
  a59 = a46 * a58;
  a54 = a54 - a59;
  a59 = a49 / a36;
  a60 = cd_splat(2.0) * a59;
  a61 = arg[3][10];
  a60 = a60 * a61;
  a60 = a60 * a35;
  a62 = arg[3][5];
  a60 = a60 * a62;
  a60 = a60 * a45;
  a63 = a23 * a38;
  a63 = a3 - a63;
  a64 = a51 * a63;
  a65 = a42 / a50;
  a66 = a23 * a31;
  a66 = a25 + a66;
  a67 = a65 * a66;
  a64 = a64 + a67;
  a60 = a60 * a64;
  a33 = a33 / a50;
  a63 = a33 * a63;
  a39 = a39 / a50;
  a66 = a39 * a66;
  a63 = a63 + a66;
  a60 = a60 * a63;
  a54 = a54 - a60;
  a60 = a59 * a61;
  a60 = a60 * a35;
  a60 = a60 * a62;
  a60 = a60 * a45;
  a66 = a63 * a63;
  a60 = a60 * a66;
  a54 = a54 + a60;
  a60 = arg[3][11];
  a50 = a59 * a60;
  a67 = a50 * a28;
  a67 = a67 * a62;
  a54 = a54 + a67;
  a67 = a56 * a28;
  a67 = a67 * a55;
  a68 = a67 * a45;
  a54 = a54 + a68;
  a68 = a53 * a57;
  a68 = a68 * a55;
  a69 = a68 * a45;
  a54 = a54 + a69;
  a69 = a61 * a28;
  a69 = a69 * a62;
  a70 = a42 / a36;
  a71 = a69 * a70;
  a54 = a54 + a71;
  a71 = a60 * a57;
  a71 = a71 * a62;
  a72 = a71 * a70;
  a54 = a54 + a72;
  a72 = a28 * a35;
  a72 = a72 * a62;
  a73 = a72 * a45;
  a54 = a54 + a73;
  a73 = a46 * a35;
  a74 = a57 * a62;
  a75 = a73 * a74;
  a54 = a54 - a75;
  a63 = a64 * a63;
  a63 = -a63;
  a63 = cd_splat(2.0) * a63;
  a75 = a62 * a70;
  a76 = a60 * a75;
  a77 = a63 * a76;
  a77 = a77 * a37;
  a54 = a54 - a77;
  a77 = a76 * a37;
  a77 = a77 * a66;
  a54 = a54 - a77;
  a77 = a59 * a62;
  a78 = a60 * a77;
  a79 = a73 * a66;
  a80 = a78 * a79;
  a54 = a54 - a80;
  a80 = a73 * a63;
  a81 = a78 * a80;
  a54 = a54 - a81;
  a75 = a61 * a75;
  a79 = a75 * a79;
  a54 = a54 - a79;
  a80 = a75 * a80;
  a54 = a54 - a80;
  a80 = a61 * a74;
  a79 = a59 * a80;
  a54 = a54 - a79;
  a54 = a52 - a54;
  a81 = a51 * a54;
  a82 = arg[1][1];
  a83 = a28 * a62;
  a50 = a50 * a83;
  a84 = a61 * a83;
  a85 = a70 * a84;
  a50 = a50 + a85;
  a85 = a60 * a74;
  a86 = a70 * a85;
  a50 = a50 + a86;
  a64 = a64 * a64;
  a86 = a37 * a64;
  a87 = a86 * a76;
  a50 = a50 + a87;
  a77 = a61 * a77;
  a87 = a86 * a77;
  a50 = a50 - a87;
  a87 = a73 * a64;
  a88 = a78 * a87;
  a50 = a50 + a88;
  a88 = a75 * a87;
  a50 = a50 + a88;
  a50 = a50 - a79;
  a50 = a82 - a50;
  a79 = a33 * a50;
  a81 = a81 - a79;
  a79 = arg[3][6];
  a56 = a56 * a56;
  a46 = a46 * a46;
  a88 = a55 * a46;
  a89 = a56 * a88;
  a89 = a79 + a89;
  a90 = a53 * a53;
  a88 = a88 * a90;
  a89 = a89 + a88;
  a45 = a45 * a45;
  a88 = a55 * a45;
  a91 = a56 * a88;
  a89 = a89 + a91;
  a88 = a90 * a88;
  a89 = a89 + a88;
  a88 = a41 * a62;
  a46 = a46 * a88;
  a89 = a89 + a46;
  a45 = a45 * a88;
  a89 = a89 + a45;
  a76 = a73 * a76;
  a45 = cd_splat(2.0) * a76;
  a89 = a89 - a45;
  a73 = a73 * a77;
  a77 = cd_splat(2.0) * a73;
  a89 = a89 + a77;
  a78 = a37 * a78;
  a77 = cd_splat(2.0) * a78;
  a89 = a89 + a77;
  a37 = a37 * a75;
  a75 = cd_splat(2.0) * a37;
  a89 = a89 + a75;
  a75 = arg[3][7];
  a77 = a61 * a61;
  a59 = a59 * a59;
  a59 = a59 * a62;
  a45 = a77 * a59;
  a45 = a75 + a45;
  a46 = a60 * a60;
  a59 = a59 * a46;
  a45 = a45 + a59;
  a70 = a70 * a70;
  a70 = a62 * a70;
  a59 = a77 * a70;
  a45 = a45 + a59;
  a70 = a46 * a70;
  a45 = a45 + a70;
  a89 = a89 + a45;
  a70 = a51 * a89;
  a73 = a73 - a76;
  a73 = a73 + a78;
  a73 = a73 + a37;
  a73 = a73 + a45;
  a37 = a33 * a73;
  a70 = a70 - a37;
  a37 = a70 * a51;
  a78 = a51 * a73;
  a76 = a33 * a45;
  a78 = a78 - a76;
  a76 = a78 * a33;
  a37 = a37 - a76;
  a76 = a49 * a63;
  a59 = a49 * a64;
  a76 = a76 + a59;
  a49 = a49 * a66;
  a76 = a76 + a49;
  a76 = a76 + a87;
  a87 = a23 * a23;
  a49 = a87 * a31;
  a76 = a76 - a49;
  a49 = a37 * a76;
  a70 = a70 * a65;
  a78 = a78 * a39;
  a70 = a70 - a78;
  a63 = a63 * a42;
  a63 = a63 + a86;
  a64 = a42 * a64;
  a63 = a63 + a64;
  a42 = a42 * a66;
  a63 = a63 + a42;
  a42 = a87 * a38;
  a63 = a63 - a42;
  a42 = a70 * a63;
  a49 = a49 + a42;
  a81 = a81 - a49;
  a26 = a26 + a81;
  a49 = arg[3][29];
  a42 = a9 * a49;
  a66 = arg[3][30];
  a64 = a12 * a66;
  a42 = a42 - a64;
  a64 = a0 + a42;
  a86 = arg[3][17];
  a64 = a64 - a86;
  a78 = arg[3][19];
  a59 = arg[3][20];
  a91 = a64 * a64;
  a12 = a12 * a49;
  a9 = a9 * a66;
  a12 = a12 + a9;
  a9 = a17 + a12;
  a92 = arg[3][18];
  a9 = a9 - a92;
  a93 = a9 * a9;
  a91 = a91 + a93;
  a93 = a78 * a78;
  a94 = a91 - a93;
  a95 = a59 * a59;
  a94 = a94 - a95;
  a96 = cd_splat(2.0) * a78;
  a96 = a96 * a59;
  a94 = a94 / a96;
  a97 = a59 * a94;
  a97 = a78 + a97;
  a98 = a97 * a64;
  a99 = arg[3][33];
  a94 = a94 * a94;
  a94 = a48 - a94;
  a94 = cd_vsqrt(a94);
  a94 = a99 * a94;
  a94 = a59 * a94;
  a100 = a94 * a9;
  a98 = a98 + a100;
  a98 = a98 / a91;
  a100 = a78 * a98;
  a100 = a64 - a100;
  a97 = a97 * a9;
  a94 = a94 * a64;
  a97 = a97 - a94;
  a97 = a97 / a91;
  a91 = a78 * a97;
  a94 = a9 - a91;
  a101 = a94 * a64;
  a102 = a9 * a100;
  a101 = a101 - a102;
  a102 = a100 / a101;
  a103 = arg[1][2];
  a104 = arg[3][26];
  a105 = a98 * a104;
  a105 = a105 * a28;
  a106 = arg[3][21];
  a105 = a105 * a106;
  a107 = arg[3][25];
  a108 = a57 * a106;
  a108 = a107 * a108;
  a109 = a98 * a108;
  a105 = a105 - a109;
  a109 = a100 / a59;
  a110 = cd_splat(2.0) * a109;
  a111 = arg[3][27];
  a110 = a110 * a111;
  a110 = a110 * a78;
  a112 = arg[3][22];
  a110 = a110 * a112;
  a110 = a110 * a97;
  a113 = a23 * a12;
  a113 = a3 - a113;
  a114 = a102 * a113;
  a115 = a94 / a101;
  a116 = a23 * a42;
  a116 = a25 + a116;
  a117 = a115 * a116;
  a114 = a114 + a117;
  a110 = a110 * a114;
  a64 = a64 / a101;
  a113 = a64 * a113;
  a9 = a9 / a101;
  a116 = a9 * a116;
  a113 = a113 + a116;
  a110 = a110 * a113;
  a105 = a105 - a110;
  a110 = a109 * a111;
  a110 = a110 * a78;
  a110 = a110 * a112;
  a110 = a110 * a97;
  a116 = a113 * a113;
  a110 = a110 * a116;
  a105 = a105 + a110;
  a110 = arg[3][28];
  a101 = a109 * a110;
  a117 = a101 * a28;
  a117 = a117 * a112;
  a105 = a105 + a117;
  a117 = a107 * a28;
  a117 = a117 * a106;
  a118 = a117 * a97;
  a105 = a105 + a118;
  a118 = a104 * a57;
  a118 = a118 * a106;
  a119 = a118 * a97;
  a105 = a105 + a119;
  a119 = a111 * a28;
  a119 = a119 * a112;
  a120 = a94 / a59;
  a121 = a119 * a120;
  a105 = a105 + a121;
  a121 = a110 * a57;
  a121 = a121 * a112;
  a122 = a121 * a120;
  a105 = a105 + a122;
  a122 = a28 * a78;
  a122 = a122 * a112;
  a123 = a122 * a97;
  a105 = a105 + a123;
  a123 = a98 * a78;
  a124 = a57 * a112;
  a125 = a123 * a124;
  a105 = a105 - a125;
  a113 = a114 * a113;
  a113 = -a113;
  a113 = cd_splat(2.0) * a113;
  a125 = a112 * a120;
  a126 = a110 * a125;
  a127 = a113 * a126;
  a127 = a127 * a91;
  a105 = a105 - a127;
  a127 = a126 * a91;
  a127 = a127 * a116;
  a105 = a105 - a127;
  a127 = a109 * a112;
  a128 = a110 * a127;
  a129 = a123 * a116;
  a130 = a128 * a129;
  a105 = a105 - a130;
  a130 = a123 * a113;
  a131 = a128 * a130;
  a105 = a105 - a131;
  a125 = a111 * a125;
  a129 = a125 * a129;
  a105 = a105 - a129;
  a130 = a125 * a130;
  a105 = a105 - a130;
  a130 = a111 * a124;
  a129 = a109 * a130;
  a105 = a105 - a129;
  a105 = a103 - a105;
  a131 = a102 * a105;
  a132 = arg[1][3];
  a133 = a28 * a112;
  a101 = a101 * a133;
  a134 = a111 * a133;
  a135 = a120 * a134;
  a101 = a101 + a135;
  a135 = a110 * a124;
  a136 = a120 * a135;
  a101 = a101 + a136;
  a114 = a114 * a114;
  a136 = a91 * a114;
  a137 = a136 * a126;
  a101 = a101 + a137;
  a127 = a111 * a127;
  a137 = a136 * a127;
  a101 = a101 - a137;
  a137 = a123 * a114;
  a138 = a128 * a137;
  a101 = a101 + a138;
  a138 = a125 * a137;
  a101 = a101 + a138;
  a101 = a101 - a129;
  a101 = a132 - a101;
  a129 = a64 * a101;
  a131 = a131 - a129;
  a129 = arg[3][23];
  a107 = a107 * a107;
  a98 = a98 * a98;
  a138 = a106 * a98;
  a139 = a107 * a138;
  a139 = a129 + a139;
  a140 = a104 * a104;
  a138 = a138 * a140;
  a139 = a139 + a138;
  a97 = a97 * a97;
  a138 = a106 * a97;
  a141 = a107 * a138;
  a139 = a139 + a141;
  a138 = a140 * a138;
  a139 = a139 + a138;
  a138 = a93 * a112;
  a98 = a98 * a138;
  a139 = a139 + a98;
  a97 = a97 * a138;
  a139 = a139 + a97;
  a126 = a123 * a126;
  a97 = cd_splat(2.0) * a126;
  a139 = a139 - a97;
  a123 = a123 * a127;
  a127 = cd_splat(2.0) * a123;
  a139 = a139 + a127;
  a128 = a91 * a128;
  a127 = cd_splat(2.0) * a128;
  a139 = a139 + a127;
  a91 = a91 * a125;
  a125 = cd_splat(2.0) * a91;
  a139 = a139 + a125;
  a125 = arg[3][24];
  a127 = a111 * a111;
  a109 = a109 * a109;
  a109 = a109 * a112;
  a97 = a127 * a109;
  a97 = a125 + a97;
  a98 = a110 * a110;
  a109 = a109 * a98;
  a97 = a97 + a109;
  a120 = a120 * a120;
  a120 = a112 * a120;
  a109 = a127 * a120;
  a97 = a97 + a109;
  a120 = a98 * a120;
  a97 = a97 + a120;
  a139 = a139 + a97;
  a120 = a102 * a139;
  a123 = a123 - a126;
  a123 = a123 + a128;
  a123 = a123 + a91;
  a123 = a123 + a97;
  a91 = a64 * a123;
  a120 = a120 - a91;
  a91 = a120 * a102;
  a128 = a102 * a123;
  a126 = a64 * a97;
  a128 = a128 - a126;
  a126 = a128 * a64;
  a91 = a91 - a126;
  a126 = a100 * a113;
  a109 = a100 * a114;
  a126 = a126 + a109;
  a100 = a100 * a116;
  a126 = a126 + a100;
  a126 = a126 + a137;
  a137 = a87 * a42;
  a126 = a126 - a137;
  a137 = a91 * a126;
  a120 = a120 * a115;
  a128 = a128 * a9;
  a120 = a120 - a128;
  a113 = a113 * a94;
  a113 = a113 + a136;
  a114 = a94 * a114;
  a113 = a113 + a114;
  a94 = a94 * a116;
  a113 = a113 + a94;
  a87 = a87 * a12;
  a113 = a113 - a87;
  a87 = a120 * a113;
  a137 = a137 + a87;
  a131 = a131 - a137;
  a26 = a26 + a131;
  a137 = a27 + a37;
  a137 = a137 + a91;
  a87 = a26 / a137;
  a89 = a65 * a89;
  a94 = a39 * a73;
  a89 = a89 - a94;
  a51 = a89 * a51;
  a73 = a65 * a73;
  a45 = a39 * a45;
  a73 = a73 - a45;
  a33 = a73 * a33;
  a51 = a51 - a33;
  a139 = a115 * a139;
  a33 = a9 * a123;
  a139 = a139 - a33;
  a102 = a139 * a102;
  a123 = a115 * a123;
  a97 = a9 * a97;
  a123 = a123 - a97;
  a64 = a123 * a64;
  a102 = a102 - a64;
  a64 = a51 + a102;
  a64 = a64 / a137;
  a97 = arg[2][1];
  a14 = a14 * a16;
  a33 = cd_vif0(a19, a14);
  a33 = a97 + a33;
  a57 = a27 * a57;
  a33 = a33 + a57;
  a54 = a65 * a54;
  a50 = a39 * a50;
  a54 = a54 - a50;
  a76 = a51 * a76;
  a89 = a89 * a65;
  a73 = a73 * a39;
  a89 = a89 - a73;
  a63 = a89 * a63;
  a76 = a76 + a63;
  a54 = a54 - a76;
  a33 = a33 + a54;
  a105 = a115 * a105;
  a101 = a9 * a101;
  a105 = a105 - a101;
  a126 = a102 * a126;
  a139 = a139 * a115;
  a123 = a123 * a9;
  a139 = a139 - a123;
  a113 = a139 * a113;
  a126 = a126 + a113;
  a105 = a105 - a126;
  a33 = a33 + a105;
  a126 = a64 * a26;
  a33 = a33 - a126;
  a126 = a27 + a89;
  a126 = a126 + a139;
  a113 = a64 * a64;
  a113 = a113 * a137;
  a126 = a126 - a113;
  a113 = a33 / a126;
  a89 = a31 * a89;
  a70 = a38 * a70;
  a89 = a89 - a70;
  a139 = a42 * a139;
  a120 = a12 * a120;
  a139 = a139 - a120;
  a120 = a89 + a139;
  a51 = a31 * a51;
  a37 = a38 * a37;
  a51 = a51 - a37;
  a102 = a42 * a102;
  a91 = a12 * a91;
  a102 = a102 - a91;
  a91 = a51 + a102;
  a91 = a91 / a137;
  a37 = a91 * a64;
  a37 = a37 * a137;
  a120 = a120 - a37;
  a120 = a120 / a126;
  a37 = arg[2][2];
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a19 = cd_vif0(a19, a18);
  a11 = a11 - a19;
  a11 = a37 + a11;
  a54 = a31 * a54;
  a81 = a38 * a81;
  a54 = a54 - a81;
  a11 = a11 + a54;
  a105 = a42 * a105;
  a131 = a12 * a131;
  a105 = a105 - a131;
  a11 = a11 + a105;
  a26 = a91 * a26;
  a33 = a120 * a33;
  a26 = a26 + a33;
  a11 = a11 - a26;
  a26 = arg[3][35];
  a89 = a89 * a31;
  a51 = a51 * a38;
  a89 = a89 - a51;
  a89 = a26 + a89;
  a139 = a139 * a42;
  a102 = a102 * a12;
  a139 = a139 - a102;
  a89 = a89 + a139;
  a139 = a91 * a91;
  a139 = a139 * a137;
  a137 = a120 * a120;
  a137 = a137 * a126;
  a139 = a139 + a137;
  a89 = a89 - a139;
  a11 = a11 / a89;
  a120 = a120 * a11;
  a113 = a113 - a120;
  a64 = a64 * a113;
  a91 = a91 * a11;
  a64 = a64 + a91;
  a87 = a87 - a64;
  a64 = a4 * a87;
  a64 = a3 + a64;
  a91 = cd_splat(2.0) * a64;
  a91 = a3 + a91;
  a120 = a4 * a3;
  a120 = a0 + a120;
  a89 = a4 * a23;
  a89 = a8 + a89;
  a139 = cd_vcos(a89);
  a137 = a139 * a10;
  a89 = cd_vsin(a89);
  a126 = a89 * a13;
  a137 = a137 - a126;
  a126 = a120 + a137;
  a126 = a126 - a15;
  a126 = a7 * a126;
  a102 = a4 * a25;
  a102 = a17 + a102;
  a12 = a89 * a10;
  a42 = a139 * a13;
  a12 = a12 + a42;
  a42 = a102 + a12;
  a42 = a42 - a20;
  a42 = a16 * a42;
  a126 = a126 + a42;
  a42 = -a126;
  a42 = cd_b2d(a6 < a42);
  a126 = a21 * a126;
  a51 = a4 * a11;
  a51 = a23 + a51;
  a38 = a51 * a12;
  a38 = a64 - a38;
  a38 = a7 * a38;
  a31 = a4 * a113;
  a31 = a25 + a31;
  a33 = a51 * a137;
  a33 = a31 + a33;
  a33 = a16 * a33;
  a38 = a38 + a33;
  a38 = a22 * a38;
  a126 = a126 + a38;
  a126 = -a126;
  a126 = cd_vfmax(a6, a126);
  a38 = a126 * a7;
  a33 = cd_vif0(a42, a38);
  a33 = a5 + a33;
  a33 = a33 + a29;
  a105 = a139 * a30;
  a131 = a89 * a32;
  a105 = a105 - a131;
  a131 = a120 + a105;
  a131 = a131 - a34;
  a54 = a131 * a131;
  a81 = a89 * a30;
  a19 = a139 * a32;
  a81 = a81 + a19;
  a19 = a102 + a81;
  a19 = a19 - a40;
  a18 = a19 * a19;
  a54 = a54 + a18;
  a18 = a54 - a41;
  a18 = a18 - a43;
  a18 = a18 / a44;
  a24 = a36 * a18;
  a24 = a35 + a24;
  a14 = a24 * a131;
  a18 = a18 * a18;
  a18 = a48 - a18;
  a18 = cd_vsqrt(a18);
  a18 = a47 * a18;
  a18 = a36 * a18;
  a70 = a18 * a19;
  a14 = a14 + a70;
  a14 = a14 / a54;
  a70 = a35 * a14;
  a70 = a131 - a70;
  a24 = a24 * a19;
  a18 = a18 * a131;
  a24 = a24 - a18;
  a24 = a24 / a54;
  a54 = a35 * a24;
  a18 = a19 - a54;
  a123 = a18 * a131;
  a9 = a19 * a70;
  a123 = a123 - a9;
  a9 = a70 / a123;
  a115 = a14 * a53;
  a115 = a115 * a28;
  a115 = a115 * a55;
  a101 = a14 * a58;
  a115 = a115 - a101;
  a101 = a70 / a36;
  a76 = cd_splat(2.0) * a101;
  a76 = a76 * a61;
  a76 = a76 * a35;
  a76 = a76 * a62;
  a76 = a76 * a24;
  a63 = a51 * a81;
  a63 = a64 - a63;
  a73 = a9 * a63;
  a39 = a18 / a123;
  a65 = a51 * a105;
  a65 = a31 + a65;
  a50 = a39 * a65;
  a73 = a73 + a50;
  a76 = a76 * a73;
  a131 = a131 / a123;
  a63 = a131 * a63;
  a19 = a19 / a123;
  a65 = a19 * a65;
  a63 = a63 + a65;
  a76 = a76 * a63;
  a115 = a115 - a76;
  a76 = a101 * a61;
  a76 = a76 * a35;
  a76 = a76 * a62;
  a76 = a76 * a24;
  a65 = a63 * a63;
  a76 = a76 * a65;
  a115 = a115 + a76;
  a76 = a101 * a60;
  a123 = a76 * a28;
  a123 = a123 * a62;
  a115 = a115 + a123;
  a123 = a67 * a24;
  a115 = a115 + a123;
  a123 = a68 * a24;
  a115 = a115 + a123;
  a123 = a18 / a36;
  a50 = a69 * a123;
  a115 = a115 + a50;
  a50 = a71 * a123;
  a115 = a115 + a50;
  a50 = a72 * a24;
  a115 = a115 + a50;
  a50 = a14 * a35;
  a45 = a50 * a74;
  a115 = a115 - a45;
  a63 = a73 * a63;
  a63 = -a63;
  a63 = cd_splat(2.0) * a63;
  a45 = a62 * a123;
  a94 = a60 * a45;
  a116 = a63 * a94;
  a116 = a116 * a54;
  a115 = a115 - a116;
  a116 = a94 * a54;
  a116 = a116 * a65;
  a115 = a115 - a116;
  a116 = a101 * a62;
  a114 = a60 * a116;
  a136 = a50 * a65;
  a128 = a114 * a136;
  a115 = a115 - a128;
  a128 = a50 * a63;
  a100 = a114 * a128;
  a115 = a115 - a100;
  a45 = a61 * a45;
  a136 = a45 * a136;
  a115 = a115 - a136;
  a128 = a45 * a128;
  a115 = a115 - a128;
  a128 = a101 * a80;
  a115 = a115 - a128;
  a115 = a52 - a115;
  a136 = a9 * a115;
  a76 = a76 * a83;
  a100 = a123 * a84;
  a76 = a76 + a100;
  a100 = a123 * a85;
  a76 = a76 + a100;
  a73 = a73 * a73;
  a100 = a54 * a73;
  a109 = a100 * a94;
  a76 = a76 + a109;
  a116 = a61 * a116;
  a109 = a100 * a116;
  a76 = a76 - a109;
  a109 = a50 * a73;
  a141 = a114 * a109;
  a76 = a76 + a141;
  a141 = a45 * a109;
  a76 = a76 + a141;
  a76 = a76 - a128;
  a76 = a82 - a76;
  a128 = a131 * a76;
  a136 = a136 - a128;
  a14 = a14 * a14;
  a128 = a55 * a14;
  a141 = a56 * a128;
  a141 = a79 + a141;
  a128 = a128 * a90;
  a141 = a141 + a128;
  a24 = a24 * a24;
  a128 = a55 * a24;
  a142 = a56 * a128;
  a141 = a141 + a142;
  a128 = a90 * a128;
  a141 = a141 + a128;
  a14 = a14 * a88;
  a141 = a141 + a14;
  a24 = a24 * a88;
  a141 = a141 + a24;
  a94 = a50 * a94;
  a24 = cd_splat(2.0) * a94;
  a141 = a141 - a24;
  a50 = a50 * a116;
  a116 = cd_splat(2.0) * a50;
  a141 = a141 + a116;
  a114 = a54 * a114;
  a116 = cd_splat(2.0) * a114;
  a141 = a141 + a116;
  a54 = a54 * a45;
  a45 = cd_splat(2.0) * a54;
  a141 = a141 + a45;
  a101 = a101 * a101;
  a101 = a101 * a62;
  a45 = a77 * a101;
  a45 = a75 + a45;
  a101 = a101 * a46;
  a45 = a45 + a101;
  a123 = a123 * a123;
  a123 = a62 * a123;
  a101 = a77 * a123;
  a45 = a45 + a101;
  a123 = a46 * a123;
  a45 = a45 + a123;
  a141 = a141 + a45;
  a123 = a9 * a141;
  a50 = a50 - a94;
  a50 = a50 + a114;
  a50 = a50 + a54;
  a50 = a50 + a45;
  a54 = a131 * a50;
  a123 = a123 - a54;
  a54 = a123 * a9;
  a114 = a9 * a50;
  a94 = a131 * a45;
  a114 = a114 - a94;
  a94 = a114 * a131;
  a54 = a54 - a94;
  a94 = a70 * a63;
  a101 = a70 * a73;
  a94 = a94 + a101;
  a70 = a70 * a65;
  a94 = a94 + a70;
  a94 = a94 + a109;
  a109 = a51 * a51;
  a70 = a109 * a105;
  a94 = a94 - a70;
  a70 = a54 * a94;
  a123 = a123 * a39;
  a114 = a114 * a19;
  a123 = a123 - a114;
  a63 = a63 * a18;
  a63 = a63 + a100;
  a73 = a18 * a73;
  a63 = a63 + a73;
  a18 = a18 * a65;
  a63 = a63 + a18;
  a18 = a109 * a81;
  a63 = a63 - a18;
  a18 = a123 * a63;
  a70 = a70 + a18;
  a136 = a136 - a70;
  a33 = a33 + a136;
  a70 = a139 * a49;
  a18 = a89 * a66;
  a70 = a70 - a18;
  a120 = a120 + a70;
  a120 = a120 - a86;
  a18 = a120 * a120;
  a89 = a89 * a49;
  a139 = a139 * a66;
  a89 = a89 + a139;
  a102 = a102 + a89;
  a102 = a102 - a92;
  a139 = a102 * a102;
  a18 = a18 + a139;
  a139 = a18 - a93;
  a139 = a139 - a95;
  a139 = a139 / a96;
  a65 = a59 * a139;
  a65 = a78 + a65;
  a73 = a65 * a120;
  a139 = a139 * a139;
  a139 = a48 - a139;
  a139 = cd_vsqrt(a139);
  a139 = a99 * a139;
  a139 = a59 * a139;
  a100 = a139 * a102;
  a73 = a73 + a100;
  a73 = a73 / a18;
  a100 = a78 * a73;
  a100 = a120 - a100;
  a65 = a65 * a102;
  a139 = a139 * a120;
  a65 = a65 - a139;
  a65 = a65 / a18;
  a18 = a78 * a65;
  a139 = a102 - a18;
  a114 = a139 * a120;
  a101 = a102 * a100;
  a114 = a114 - a101;
  a101 = a100 / a114;
  a116 = a73 * a104;
  a116 = a116 * a28;
  a116 = a116 * a106;
  a24 = a73 * a108;
  a116 = a116 - a24;
  a24 = a100 / a59;
  a14 = cd_splat(2.0) * a24;
  a14 = a14 * a111;
  a14 = a14 * a78;
  a14 = a14 * a112;
  a14 = a14 * a65;
  a128 = a51 * a89;
  a128 = a64 - a128;
  a142 = a101 * a128;
  a143 = a139 / a114;
  a144 = a51 * a70;
  a144 = a31 + a144;
  a145 = a143 * a144;
  a142 = a142 + a145;
  a14 = a14 * a142;
  a120 = a120 / a114;
  a128 = a120 * a128;
  a102 = a102 / a114;
  a144 = a102 * a144;
  a128 = a128 + a144;
  a14 = a14 * a128;
  a116 = a116 - a14;
  a14 = a24 * a111;
  a14 = a14 * a78;
  a14 = a14 * a112;
  a14 = a14 * a65;
  a144 = a128 * a128;
  a14 = a14 * a144;
  a116 = a116 + a14;
  a14 = a24 * a110;
  a114 = a14 * a28;
  a114 = a114 * a112;
  a116 = a116 + a114;
  a114 = a117 * a65;
  a116 = a116 + a114;
  a114 = a118 * a65;
  a116 = a116 + a114;
  a114 = a139 / a59;
  a145 = a119 * a114;
  a116 = a116 + a145;
  a145 = a121 * a114;
  a116 = a116 + a145;
  a145 = a122 * a65;
  a116 = a116 + a145;
  a145 = a73 * a78;
  a146 = a145 * a124;
  a116 = a116 - a146;
  a128 = a142 * a128;
  a128 = -a128;
  a128 = cd_splat(2.0) * a128;
  a146 = a112 * a114;
  a147 = a110 * a146;
  a148 = a128 * a147;
  a148 = a148 * a18;
  a116 = a116 - a148;
  a148 = a147 * a18;
  a148 = a148 * a144;
  a116 = a116 - a148;
  a148 = a24 * a112;
  a149 = a110 * a148;
  a150 = a145 * a144;
  a151 = a149 * a150;
  a116 = a116 - a151;
  a151 = a145 * a128;
  a152 = a149 * a151;
  a116 = a116 - a152;
  a146 = a111 * a146;
  a150 = a146 * a150;
  a116 = a116 - a150;
  a151 = a146 * a151;
  a116 = a116 - a151;
  a151 = a24 * a130;
  a116 = a116 - a151;
  a116 = a103 - a116;
  a150 = a101 * a116;
  a14 = a14 * a133;
  a152 = a114 * a134;
  a14 = a14 + a152;
  a152 = a114 * a135;
  a14 = a14 + a152;
  a142 = a142 * a142;
  a152 = a18 * a142;
  a153 = a152 * a147;
  a14 = a14 + a153;
  a148 = a111 * a148;
  a153 = a152 * a148;
  a14 = a14 - a153;
  a153 = a145 * a142;
  a154 = a149 * a153;
  a14 = a14 + a154;
  a154 = a146 * a153;
  a14 = a14 + a154;
  a14 = a14 - a151;
  a14 = a132 - a14;
  a151 = a120 * a14;
  a150 = a150 - a151;
  a73 = a73 * a73;
  a151 = a106 * a73;
  a154 = a107 * a151;
  a154 = a129 + a154;
  a151 = a151 * a140;
  a154 = a154 + a151;
  a65 = a65 * a65;
  a151 = a106 * a65;
  a155 = a107 * a151;
  a154 = a154 + a155;
  a151 = a140 * a151;
  a154 = a154 + a151;
  a73 = a73 * a138;
  a154 = a154 + a73;
  a65 = a65 * a138;
  a154 = a154 + a65;
  a147 = a145 * a147;
  a65 = cd_splat(2.0) * a147;
  a154 = a154 - a65;
  a145 = a145 * a148;
  a148 = cd_splat(2.0) * a145;
  a154 = a154 + a148;
  a149 = a18 * a149;
  a148 = cd_splat(2.0) * a149;
  a154 = a154 + a148;
  a18 = a18 * a146;
  a146 = cd_splat(2.0) * a18;
  a154 = a154 + a146;
  a24 = a24 * a24;
  a24 = a24 * a112;
  a146 = a127 * a24;
  a146 = a125 + a146;
  a24 = a24 * a98;
  a146 = a146 + a24;
  a114 = a114 * a114;
  a114 = a112 * a114;
  a24 = a127 * a114;
  a146 = a146 + a24;
  a114 = a98 * a114;
  a146 = a146 + a114;
  a154 = a154 + a146;
  a114 = a101 * a154;
  a145 = a145 - a147;
  a145 = a145 + a149;
  a145 = a145 + a18;
  a145 = a145 + a146;
  a18 = a120 * a145;
  a114 = a114 - a18;
  a18 = a114 * a101;
  a149 = a101 * a145;
  a147 = a120 * a146;
  a149 = a149 - a147;
  a147 = a149 * a120;
  a18 = a18 - a147;
  a147 = a100 * a128;
  a24 = a100 * a142;
  a147 = a147 + a24;
  a100 = a100 * a144;
  a147 = a147 + a100;
  a147 = a147 + a153;
  a153 = a109 * a70;
  a147 = a147 - a153;
  a153 = a18 * a147;
  a114 = a114 * a143;
  a149 = a149 * a102;
  a114 = a114 - a149;
  a128 = a128 * a139;
  a128 = a128 + a152;
  a142 = a139 * a142;
  a128 = a128 + a142;
  a139 = a139 * a144;
  a128 = a128 + a139;
  a109 = a109 * a89;
  a128 = a128 - a109;
  a109 = a114 * a128;
  a153 = a153 + a109;
  a150 = a150 - a153;
  a33 = a33 + a150;
  a153 = a27 + a54;
  a153 = a153 + a18;
  a109 = a33 / a153;
  a141 = a39 * a141;
  a139 = a19 * a50;
  a141 = a141 - a139;
  a9 = a141 * a9;
  a50 = a39 * a50;
  a45 = a19 * a45;
  a50 = a50 - a45;
  a131 = a50 * a131;
  a9 = a9 - a131;
  a154 = a143 * a154;
  a131 = a102 * a145;
  a154 = a154 - a131;
  a101 = a154 * a101;
  a145 = a143 * a145;
  a146 = a102 * a146;
  a145 = a145 - a146;
  a120 = a145 * a120;
  a101 = a101 - a120;
  a120 = a9 + a101;
  a120 = a120 / a153;
  a126 = a126 * a16;
  a146 = cd_vif0(a42, a126);
  a146 = a97 + a146;
  a146 = a146 + a57;
  a115 = a39 * a115;
  a76 = a19 * a76;
  a115 = a115 - a76;
  a94 = a9 * a94;
  a141 = a141 * a39;
  a50 = a50 * a19;
  a141 = a141 - a50;
  a63 = a141 * a63;
  a94 = a94 + a63;
  a115 = a115 - a94;
  a146 = a146 + a115;
  a116 = a143 * a116;
  a14 = a102 * a14;
  a116 = a116 - a14;
  a147 = a101 * a147;
  a154 = a154 * a143;
  a145 = a145 * a102;
  a154 = a154 - a145;
  a128 = a154 * a128;
  a147 = a147 + a128;
  a116 = a116 - a147;
  a146 = a146 + a116;
  a147 = a120 * a33;
  a146 = a146 - a147;
  a147 = a27 + a141;
  a147 = a147 + a154;
  a128 = a120 * a120;
  a128 = a128 * a153;
  a147 = a147 - a128;
  a128 = a146 / a147;
  a141 = a105 * a141;
  a123 = a81 * a123;
  a141 = a141 - a123;
  a154 = a70 * a154;
  a114 = a89 * a114;
  a154 = a154 - a114;
  a114 = a141 + a154;
  a9 = a105 * a9;
  a54 = a81 * a54;
  a9 = a9 - a54;
  a101 = a70 * a101;
  a18 = a89 * a18;
  a101 = a101 - a18;
  a18 = a9 + a101;
  a18 = a18 / a153;
  a54 = a18 * a120;
  a54 = a54 * a153;
  a114 = a114 - a54;
  a114 = a114 / a147;
  a137 = a137 * a126;
  a137 = cd_vif0(a42, a137);
  a12 = a12 * a38;
  a42 = cd_vif0(a42, a12);
  a137 = a137 - a42;
  a137 = a37 + a137;
  a115 = a105 * a115;
  a136 = a81 * a136;
  a115 = a115 - a136;
  a137 = a137 + a115;
  a116 = a70 * a116;
  a150 = a89 * a150;
  a116 = a116 - a150;
  a137 = a137 + a116;
  a33 = a18 * a33;
  a146 = a114 * a146;
  a33 = a33 + a146;
  a137 = a137 - a33;
  a141 = a141 * a105;
  a9 = a9 * a81;
  a141 = a141 - a9;
  a141 = a26 + a141;
  a154 = a154 * a70;
  a101 = a101 * a89;
  a154 = a154 - a101;
  a141 = a141 + a154;
  a154 = a18 * a18;
  a154 = a154 * a153;
  a153 = a114 * a114;
  a153 = a153 * a147;
  a154 = a154 + a153;
  a141 = a141 - a154;
  a137 = a137 / a141;
  a114 = a114 * a137;
  a128 = a128 - a114;
  a120 = a120 * a128;
  a18 = a18 * a137;
  a120 = a120 + a18;
  a109 = a109 - a120;
  a120 = a4 * a109;
  a120 = a3 + a120;
  a18 = cd_splat(2.0) * a120;
  a91 = a91 + a18;
  a64 = a4 * a64;
  a64 = a0 + a64;
  a18 = a4 * a51;
  a18 = a8 + a18;
  a114 = cd_vcos(a18);
  a141 = a114 * a10;
  a18 = cd_vsin(a18);
  a154 = a18 * a13;
  a141 = a141 - a154;
  a154 = a64 + a141;
  a154 = a154 - a15;
  a154 = a7 * a154;
  a153 = a4 * a31;
  a153 = a17 + a153;
  a147 = a18 * a10;
  a101 = a114 * a13;
  a147 = a147 + a101;
  a101 = a153 + a147;
  a101 = a101 - a20;
  a101 = a16 * a101;
  a154 = a154 + a101;
  a101 = -a154;
  a101 = cd_b2d(a6 < a101);
  a154 = a21 * a154;
  a89 = a4 * a137;
  a89 = a23 + a89;
  a70 = a89 * a147;
  a70 = a120 - a70;
  a70 = a7 * a70;
  a4 = a4 * a128;
  a4 = a25 + a4;
  a9 = a89 * a141;
  a9 = a4 + a9;
  a9 = a16 * a9;
  a70 = a70 + a9;
  a70 = a22 * a70;
  a154 = a154 + a70;
  a154 = -a154;
  a154 = cd_vfmax(a6, a154);
  a70 = a154 * a7;
  a9 = cd_vif0(a101, a70);
  a9 = a5 + a9;
  a9 = a9 + a29;
  a81 = a114 * a30;
  a105 = a18 * a32;
  a81 = a81 - a105;
  a105 = a64 + a81;
  a105 = a105 - a34;
  a33 = a105 * a105;
  a146 = a18 * a30;
  a116 = a114 * a32;
  a146 = a146 + a116;
  a116 = a153 + a146;
  a116 = a116 - a40;
  a150 = a116 * a116;
  a33 = a33 + a150;
  a150 = a33 - a41;
  a150 = a150 - a43;
  a150 = a150 / a44;
  a115 = a36 * a150;
  a115 = a35 + a115;
  a136 = a115 * a105;
  a150 = a150 * a150;
  a150 = a48 - a150;
  a150 = cd_vsqrt(a150);
  a150 = a47 * a150;
  a150 = a36 * a150;
  a42 = a150 * a116;
  a136 = a136 + a42;
  a136 = a136 / a33;
  a42 = a35 * a136;
  a42 = a105 - a42;
  a115 = a115 * a116;
  a150 = a150 * a105;
  a115 = a115 - a150;
  a115 = a115 / a33;
  a33 = a35 * a115;
  a150 = a116 - a33;
  a12 = a150 * a105;
  a38 = a116 * a42;
  a12 = a12 - a38;
  a38 = a42 / a12;
  a126 = a136 * a53;
  a126 = a126 * a28;
  a126 = a126 * a55;
  a54 = a136 * a58;
  a126 = a126 - a54;
  a54 = a42 / a36;
  a123 = cd_splat(2.0) * a54;
  a123 = a123 * a61;
  a123 = a123 * a35;
  a123 = a123 * a62;
  a123 = a123 * a115;
  a145 = a89 * a146;
  a145 = a120 - a145;
  a102 = a38 * a145;
  a143 = a150 / a12;
  a14 = a89 * a81;
  a14 = a4 + a14;
  a94 = a143 * a14;
  a102 = a102 + a94;
  a123 = a123 * a102;
  a105 = a105 / a12;
  a145 = a105 * a145;
  a116 = a116 / a12;
  a14 = a116 * a14;
  a145 = a145 + a14;
  a123 = a123 * a145;
  a126 = a126 - a123;
  a123 = a54 * a61;
  a123 = a123 * a35;
  a123 = a123 * a62;
  a123 = a123 * a115;
  a14 = a145 * a145;
  a123 = a123 * a14;
  a126 = a126 + a123;
  a123 = a54 * a60;
  a12 = a123 * a28;
  a12 = a12 * a62;
  a126 = a126 + a12;
  a12 = a67 * a115;
  a126 = a126 + a12;
  a12 = a68 * a115;
  a126 = a126 + a12;
  a12 = a150 / a36;
  a94 = a69 * a12;
  a126 = a126 + a94;
  a94 = a71 * a12;
  a126 = a126 + a94;
  a94 = a72 * a115;
  a126 = a126 + a94;
  a94 = a136 * a35;
  a63 = a94 * a74;
  a126 = a126 - a63;
  a145 = a102 * a145;
  a145 = -a145;
  a145 = cd_splat(2.0) * a145;
  a63 = a62 * a12;
  a50 = a60 * a63;
  a19 = a145 * a50;
  a19 = a19 * a33;
  a126 = a126 - a19;
  a19 = a50 * a33;
  a19 = a19 * a14;
  a126 = a126 - a19;
  a19 = a54 * a62;
  a39 = a60 * a19;
  a76 = a94 * a14;
  a131 = a39 * a76;
  a126 = a126 - a131;
  a131 = a94 * a145;
  a45 = a39 * a131;
  a126 = a126 - a45;
  a63 = a61 * a63;
  a76 = a63 * a76;
  a126 = a126 - a76;
  a131 = a63 * a131;
  a126 = a126 - a131;
  a131 = a54 * a80;
  a126 = a126 - a131;
  a126 = a52 - a126;
  a76 = a38 * a126;
  a123 = a123 * a83;
  a45 = a12 * a84;
  a123 = a123 + a45;
  a45 = a12 * a85;
  a123 = a123 + a45;
  a102 = a102 * a102;
  a45 = a33 * a102;
  a139 = a45 * a50;
  a123 = a123 + a139;
  a19 = a61 * a19;
  a139 = a45 * a19;
  a123 = a123 - a139;
  a139 = a94 * a102;
  a144 = a39 * a139;
  a123 = a123 + a144;
  a144 = a63 * a139;
  a123 = a123 + a144;
  a123 = a123 - a131;
  a123 = a82 - a123;
  a131 = a105 * a123;
  a76 = a76 - a131;
  a136 = a136 * a136;
  a131 = a55 * a136;
  a144 = a56 * a131;
  a144 = a79 + a144;
  a131 = a131 * a90;
  a144 = a144 + a131;
  a115 = a115 * a115;
  a131 = a55 * a115;
  a142 = a56 * a131;
  a144 = a144 + a142;
  a131 = a90 * a131;
  a144 = a144 + a131;
  a136 = a136 * a88;
  a144 = a144 + a136;
  a115 = a115 * a88;
  a144 = a144 + a115;
  a50 = a94 * a50;
  a115 = cd_splat(2.0) * a50;
  a144 = a144 - a115;
  a94 = a94 * a19;
  a19 = cd_splat(2.0) * a94;
  a144 = a144 + a19;
  a39 = a33 * a39;
  a19 = cd_splat(2.0) * a39;
  a144 = a144 + a19;
  a33 = a33 * a63;
  a63 = cd_splat(2.0) * a33;
  a144 = a144 + a63;
  a54 = a54 * a54;
  a54 = a54 * a62;
  a63 = a77 * a54;
  a63 = a75 + a63;
  a54 = a54 * a46;
  a63 = a63 + a54;
  a12 = a12 * a12;
  a12 = a62 * a12;
  a54 = a77 * a12;
  a63 = a63 + a54;
  a12 = a46 * a12;
  a63 = a63 + a12;
  a144 = a144 + a63;
  a12 = a38 * a144;
  a94 = a94 - a50;
  a94 = a94 + a39;
  a94 = a94 + a33;
  a94 = a94 + a63;
  a33 = a105 * a94;
  a12 = a12 - a33;
  a33 = a12 * a38;
  a39 = a38 * a94;
  a50 = a105 * a63;
  a39 = a39 - a50;
  a50 = a39 * a105;
  a33 = a33 - a50;
  a50 = a42 * a145;
  a54 = a42 * a102;
  a50 = a50 + a54;
  a42 = a42 * a14;
  a50 = a50 + a42;
  a50 = a50 + a139;
  a139 = a89 * a89;
  a42 = a139 * a81;
  a50 = a50 - a42;
  a42 = a33 * a50;
  a12 = a12 * a143;
  a39 = a39 * a116;
  a12 = a12 - a39;
  a145 = a145 * a150;
  a145 = a145 + a45;
  a102 = a150 * a102;
  a145 = a145 + a102;
  a150 = a150 * a14;
  a145 = a145 + a150;
  a150 = a139 * a146;
  a145 = a145 - a150;
  a150 = a12 * a145;
  a42 = a42 + a150;
  a76 = a76 - a42;
  a9 = a9 + a76;
  a42 = a114 * a49;
  a150 = a18 * a66;
  a42 = a42 - a150;
  a64 = a64 + a42;
  a64 = a64 - a86;
  a150 = a64 * a64;
  a18 = a18 * a49;
  a114 = a114 * a66;
  a18 = a18 + a114;
  a153 = a153 + a18;
  a153 = a153 - a92;
  a114 = a153 * a153;
  a150 = a150 + a114;
  a114 = a150 - a93;
  a114 = a114 - a95;
  a114 = a114 / a96;
  a14 = a59 * a114;
  a14 = a78 + a14;
  a102 = a14 * a64;
  a114 = a114 * a114;
  a114 = a48 - a114;
  a114 = cd_vsqrt(a114);
  a114 = a99 * a114;
  a114 = a59 * a114;
  a45 = a114 * a153;
  a102 = a102 + a45;
  a102 = a102 / a150;
  a45 = a78 * a102;
  a45 = a64 - a45;
  a14 = a14 * a153;
  a114 = a114 * a64;
  a14 = a14 - a114;
  a14 = a14 / a150;
  a150 = a78 * a14;
  a114 = a153 - a150;
  a39 = a114 * a64;
  a54 = a153 * a45;
  a39 = a39 - a54;
  a54 = a45 / a39;
  a19 = a102 * a104;
  a19 = a19 * a28;
  a19 = a19 * a106;
  a115 = a102 * a108;
  a19 = a19 - a115;
  a115 = a45 / a59;
  a136 = cd_splat(2.0) * a115;
  a136 = a136 * a111;
  a136 = a136 * a78;
  a136 = a136 * a112;
  a136 = a136 * a14;
  a131 = a89 * a18;
  a131 = a120 - a131;
  a142 = a54 * a131;
  a152 = a114 / a39;
  a149 = a89 * a42;
  a149 = a4 + a149;
  a100 = a152 * a149;
  a142 = a142 + a100;
  a136 = a136 * a142;
  a64 = a64 / a39;
  a131 = a64 * a131;
  a153 = a153 / a39;
  a149 = a153 * a149;
  a131 = a131 + a149;
  a136 = a136 * a131;
  a19 = a19 - a136;
  a136 = a115 * a111;
  a136 = a136 * a78;
  a136 = a136 * a112;
  a136 = a136 * a14;
  a149 = a131 * a131;
  a136 = a136 * a149;
  a19 = a19 + a136;
  a136 = a115 * a110;
  a39 = a136 * a28;
  a39 = a39 * a112;
  a19 = a19 + a39;
  a39 = a117 * a14;
  a19 = a19 + a39;
  a39 = a118 * a14;
  a19 = a19 + a39;
  a39 = a114 / a59;
  a100 = a119 * a39;
  a19 = a19 + a100;
  a100 = a121 * a39;
  a19 = a19 + a100;
  a100 = a122 * a14;
  a19 = a19 + a100;
  a100 = a102 * a78;
  a24 = a100 * a124;
  a19 = a19 - a24;
  a131 = a142 * a131;
  a131 = -a131;
  a131 = cd_splat(2.0) * a131;
  a24 = a112 * a39;
  a148 = a110 * a24;
  a65 = a131 * a148;
  a65 = a65 * a150;
  a19 = a19 - a65;
  a65 = a148 * a150;
  a65 = a65 * a149;
  a19 = a19 - a65;
  a65 = a115 * a112;
  a73 = a110 * a65;
  a151 = a100 * a149;
  a155 = a73 * a151;
  a19 = a19 - a155;
  a155 = a100 * a131;
  a156 = a73 * a155;
  a19 = a19 - a156;
  a24 = a111 * a24;
  a151 = a24 * a151;
  a19 = a19 - a151;
  a155 = a24 * a155;
  a19 = a19 - a155;
  a155 = a115 * a130;
  a19 = a19 - a155;
  a19 = a103 - a19;
  a151 = a54 * a19;
  a136 = a136 * a133;
  a156 = a39 * a134;
  a136 = a136 + a156;
  a156 = a39 * a135;
  a136 = a136 + a156;
  a142 = a142 * a142;
  a156 = a150 * a142;
  a157 = a156 * a148;
  a136 = a136 + a157;
  a65 = a111 * a65;
  a157 = a156 * a65;
  a136 = a136 - a157;
  a157 = a100 * a142;
  a158 = a73 * a157;
  a136 = a136 + a158;
  a158 = a24 * a157;
  a136 = a136 + a158;
  a136 = a136 - a155;
  a136 = a132 - a136;
  a155 = a64 * a136;
  a151 = a151 - a155;
  a102 = a102 * a102;
  a155 = a106 * a102;
  a158 = a107 * a155;
  a158 = a129 + a158;
  a155 = a155 * a140;
  a158 = a158 + a155;
  a14 = a14 * a14;
  a155 = a106 * a14;
  a159 = a107 * a155;
  a158 = a158 + a159;
  a155 = a140 * a155;
  a158 = a158 + a155;
  a102 = a102 * a138;
  a158 = a158 + a102;
  a14 = a14 * a138;
  a158 = a158 + a14;
  a148 = a100 * a148;
  a14 = cd_splat(2.0) * a148;
  a158 = a158 - a14;
  a100 = a100 * a65;
  a65 = cd_splat(2.0) * a100;
  a158 = a158 + a65;
  a73 = a150 * a73;
  a65 = cd_splat(2.0) * a73;
  a158 = a158 + a65;
  a150 = a150 * a24;
  a24 = cd_splat(2.0) * a150;
  a158 = a158 + a24;
  a115 = a115 * a115;
  a115 = a115 * a112;
  a24 = a127 * a115;
  a24 = a125 + a24;
  a115 = a115 * a98;
  a24 = a24 + a115;
  a39 = a39 * a39;
  a39 = a112 * a39;
  a115 = a127 * a39;
  a24 = a24 + a115;
  a39 = a98 * a39;
  a24 = a24 + a39;
  a158 = a158 + a24;
  a39 = a54 * a158;
  a100 = a100 - a148;
  a100 = a100 + a73;
  a100 = a100 + a150;
  a100 = a100 + a24;
  a150 = a64 * a100;
  a39 = a39 - a150;
  a150 = a39 * a54;
  a73 = a54 * a100;
  a148 = a64 * a24;
  a73 = a73 - a148;
  a148 = a73 * a64;
  a150 = a150 - a148;
  a148 = a45 * a131;
  a115 = a45 * a142;
  a148 = a148 + a115;
  a45 = a45 * a149;
  a148 = a148 + a45;
  a148 = a148 + a157;
  a157 = a139 * a42;
  a148 = a148 - a157;
  a157 = a150 * a148;
  a39 = a39 * a152;
  a73 = a73 * a153;
  a39 = a39 - a73;
  a131 = a131 * a114;
  a131 = a131 + a156;
  a142 = a114 * a142;
  a131 = a131 + a142;
  a114 = a114 * a149;
  a131 = a131 + a114;
  a139 = a139 * a18;
  a131 = a131 - a139;
  a139 = a39 * a131;
  a157 = a157 + a139;
  a151 = a151 - a157;
  a9 = a9 + a151;
  a157 = a27 + a33;
  a157 = a157 + a150;
  a139 = a9 / a157;
  a144 = a143 * a144;
  a114 = a116 * a94;
  a144 = a144 - a114;
  a38 = a144 * a38;
  a94 = a143 * a94;
  a63 = a116 * a63;
  a94 = a94 - a63;
  a105 = a94 * a105;
  a38 = a38 - a105;
  a158 = a152 * a158;
  a105 = a153 * a100;
  a158 = a158 - a105;
  a54 = a158 * a54;
  a100 = a152 * a100;
  a24 = a153 * a24;
  a100 = a100 - a24;
  a64 = a100 * a64;
  a54 = a54 - a64;
  a64 = a38 + a54;
  a64 = a64 / a157;
  a154 = a154 * a16;
  a24 = cd_vif0(a101, a154);
  a24 = a97 + a24;
  a24 = a24 + a57;
  a126 = a143 * a126;
  a123 = a116 * a123;
  a126 = a126 - a123;
  a50 = a38 * a50;
  a144 = a144 * a143;
  a94 = a94 * a116;
  a144 = a144 - a94;
  a145 = a144 * a145;
  a50 = a50 + a145;
  a126 = a126 - a50;
  a24 = a24 + a126;
  a19 = a152 * a19;
  a136 = a153 * a136;
  a19 = a19 - a136;
  a148 = a54 * a148;
  a158 = a158 * a152;
  a100 = a100 * a153;
  a158 = a158 - a100;
  a131 = a158 * a131;
  a148 = a148 + a131;
  a19 = a19 - a148;
  a24 = a24 + a19;
  a148 = a64 * a9;
  a24 = a24 - a148;
  a148 = a27 + a144;
  a148 = a148 + a158;
  a131 = a64 * a64;
  a131 = a131 * a157;
  a148 = a148 - a131;
  a131 = a24 / a148;
  a144 = a81 * a144;
  a12 = a146 * a12;
  a144 = a144 - a12;
  a158 = a42 * a158;
  a39 = a18 * a39;
  a158 = a158 - a39;
  a39 = a144 + a158;
  a38 = a81 * a38;
  a33 = a146 * a33;
  a38 = a38 - a33;
  a54 = a42 * a54;
  a150 = a18 * a150;
  a54 = a54 - a150;
  a150 = a38 + a54;
  a150 = a150 / a157;
  a33 = a150 * a64;
  a33 = a33 * a157;
  a39 = a39 - a33;
  a39 = a39 / a148;
  a141 = a141 * a154;
  a141 = cd_vif0(a101, a141);
  a147 = a147 * a70;
  a101 = cd_vif0(a101, a147);
  a141 = a141 - a101;
  a141 = a37 + a141;
  a126 = a81 * a126;
  a76 = a146 * a76;
  a126 = a126 - a76;
  a141 = a141 + a126;
  a19 = a42 * a19;
  a151 = a18 * a151;
  a19 = a19 - a151;
  a141 = a141 + a19;
  a9 = a150 * a9;
  a24 = a39 * a24;
  a9 = a9 + a24;
  a141 = a141 - a9;
  a144 = a144 * a81;
  a38 = a38 * a146;
  a144 = a144 - a38;
  a144 = a26 + a144;
  a158 = a158 * a42;
  a54 = a54 * a18;
  a158 = a158 - a54;
  a144 = a144 + a158;
  a158 = a150 * a150;
  a158 = a158 * a157;
  a157 = a39 * a39;
  a157 = a157 * a148;
  a158 = a158 + a157;
  a144 = a144 - a158;
  a141 = a141 / a144;
  a39 = a39 * a141;
  a131 = a131 - a39;
  a64 = a64 * a131;
  a150 = a150 * a141;
  a64 = a64 + a150;
  a139 = a139 - a64;
  a64 = a1 * a139;
  a64 = a3 + a64;
  a91 = a91 + a64;
  a91 = a2 * a91;
  a91 = a0 + a91;
  res[0][0] = a91;
  a31 = cd_splat(2.0) * a31;
  a31 = a25 + a31;
  a91 = cd_splat(2.0) * a4;
  a31 = a31 + a91;
  a91 = a1 * a131;
  a91 = a25 + a91;
  a31 = a31 + a91;
  a31 = a2 * a31;
  a31 = a17 + a31;
  res[0][1] = a31;
  a51 = cd_splat(2.0) * a51;
  a51 = a23 + a51;
  a31 = cd_splat(2.0) * a89;
  a51 = a51 + a31;
  a31 = a1 * a141;
  a31 = a23 + a31;
  a51 = a51 + a31;
  a51 = a2 * a51;
  a51 = a8 + a51;
  res[0][2] = a51;
  a109 = cd_splat(2.0) * a109;
  a87 = a87 + a109;
  a139 = cd_splat(2.0) * a139;
  a87 = a87 + a139;
  a120 = a1 * a120;
  a0 = a0 + a120;
  a89 = a1 * a89;
  a8 = a8 + a89;
  a89 = cd_vcos(a8);
  a120 = a89 * a10;
  a8 = cd_vsin(a8);
  a139 = a8 * a13;
  a120 = a120 - a139;
  a139 = a0 + a120;
  a139 = a139 - a15;
  a139 = a7 * a139;
  a1 = a1 * a4;
  a17 = a17 + a1;
  a10 = a8 * a10;
  a13 = a89 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a139 = a139 + a13;
  a13 = -a139;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a139;
  a139 = a31 * a10;
  a139 = a64 - a139;
  a139 = a7 * a139;
  a20 = a31 * a120;
  a20 = a91 + a20;
  a20 = a16 * a20;
  a139 = a139 + a20;
  a22 = a22 * a139;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a29 = a89 * a30;
  a21 = a8 * a32;
  a29 = a29 - a21;
  a21 = a0 + a29;
  a21 = a21 - a34;
  a34 = a21 * a21;
  a30 = a8 * a30;
  a32 = a89 * a32;
  a30 = a30 + a32;
  a32 = a17 + a30;
  a32 = a32 - a40;
  a40 = a32 * a32;
  a34 = a34 + a40;
  a41 = a34 - a41;
  a41 = a41 - a43;
  a41 = a41 / a44;
  a44 = a36 * a41;
  a44 = a35 + a44;
  a43 = a44 * a21;
  a41 = a41 * a41;
  a41 = a48 - a41;
  a41 = cd_vsqrt(a41);
  a47 = a47 * a41;
  a47 = a36 * a47;
  a41 = a47 * a32;
  a43 = a43 + a41;
  a43 = a43 / a34;
  a41 = a35 * a43;
  a41 = a21 - a41;
  a44 = a44 * a32;
  a47 = a47 * a21;
  a44 = a44 - a47;
  a44 = a44 / a34;
  a34 = a35 * a44;
  a47 = a32 - a34;
  a40 = a47 * a21;
  a22 = a32 * a41;
  a40 = a40 - a22;
  a22 = a41 / a40;
  a53 = a43 * a53;
  a53 = a53 * a28;
  a53 = a53 * a55;
  a58 = a43 * a58;
  a53 = a53 - a58;
  a58 = a41 / a36;
  a139 = cd_splat(2.0) * a58;
  a139 = a139 * a61;
  a139 = a139 * a35;
  a139 = a139 * a62;
  a139 = a139 * a44;
  a20 = a31 * a30;
  a20 = a64 - a20;
  a1 = a22 * a20;
  a4 = a47 / a40;
  a15 = a31 * a29;
  a15 = a91 + a15;
  a109 = a4 * a15;
  a1 = a1 + a109;
  a139 = a139 * a1;
  a21 = a21 / a40;
  a20 = a21 * a20;
  a32 = a32 / a40;
  a15 = a32 * a15;
  a20 = a20 + a15;
  a139 = a139 * a20;
  a53 = a53 - a139;
  a139 = a58 * a61;
  a139 = a139 * a35;
  a139 = a139 * a62;
  a139 = a139 * a44;
  a15 = a20 * a20;
  a139 = a139 * a15;
  a53 = a53 + a139;
  a139 = a58 * a60;
  a40 = a139 * a28;
  a40 = a40 * a62;
  a53 = a53 + a40;
  a67 = a67 * a44;
  a53 = a53 + a67;
  a68 = a68 * a44;
  a53 = a53 + a68;
  a36 = a47 / a36;
  a69 = a69 * a36;
  a53 = a53 + a69;
  a71 = a71 * a36;
  a53 = a53 + a71;
  a72 = a72 * a44;
  a53 = a53 + a72;
  a35 = a43 * a35;
  a74 = a35 * a74;
  a53 = a53 - a74;
  a20 = a1 * a20;
  a20 = -a20;
  a20 = cd_splat(2.0) * a20;
  a74 = a62 * a36;
  a72 = a60 * a74;
  a71 = a20 * a72;
  a71 = a71 * a34;
  a53 = a53 - a71;
  a71 = a72 * a34;
  a71 = a71 * a15;
  a53 = a53 - a71;
  a71 = a58 * a62;
  a60 = a60 * a71;
  a69 = a35 * a15;
  a68 = a60 * a69;
  a53 = a53 - a68;
  a68 = a35 * a20;
  a67 = a60 * a68;
  a53 = a53 - a67;
  a74 = a61 * a74;
  a69 = a74 * a69;
  a53 = a53 - a69;
  a68 = a74 * a68;
  a53 = a53 - a68;
  a80 = a58 * a80;
  a53 = a53 - a80;
  a52 = a52 - a53;
  a53 = a22 * a52;
  a139 = a139 * a83;
  a84 = a36 * a84;
  a139 = a139 + a84;
  a85 = a36 * a85;
  a139 = a139 + a85;
  a1 = a1 * a1;
  a85 = a34 * a1;
  a84 = a85 * a72;
  a139 = a139 + a84;
  a61 = a61 * a71;
  a71 = a85 * a61;
  a139 = a139 - a71;
  a71 = a35 * a1;
  a84 = a60 * a71;
  a139 = a139 + a84;
  a84 = a74 * a71;
  a139 = a139 + a84;
  a139 = a139 - a80;
  a82 = a82 - a139;
  a139 = a21 * a82;
  a53 = a53 - a139;
  a43 = a43 * a43;
  a139 = a55 * a43;
  a80 = a56 * a139;
  a79 = a79 + a80;
  a139 = a139 * a90;
  a79 = a79 + a139;
  a44 = a44 * a44;
  a55 = a55 * a44;
  a56 = a56 * a55;
  a79 = a79 + a56;
  a90 = a90 * a55;
  a79 = a79 + a90;
  a43 = a43 * a88;
  a79 = a79 + a43;
  a44 = a44 * a88;
  a79 = a79 + a44;
  a72 = a35 * a72;
  a44 = cd_splat(2.0) * a72;
  a79 = a79 - a44;
  a35 = a35 * a61;
  a61 = cd_splat(2.0) * a35;
  a79 = a79 + a61;
  a60 = a34 * a60;
  a61 = cd_splat(2.0) * a60;
  a79 = a79 + a61;
  a34 = a34 * a74;
  a74 = cd_splat(2.0) * a34;
  a79 = a79 + a74;
  a58 = a58 * a58;
  a58 = a58 * a62;
  a74 = a77 * a58;
  a75 = a75 + a74;
  a58 = a58 * a46;
  a75 = a75 + a58;
  a36 = a36 * a36;
  a62 = a62 * a36;
  a77 = a77 * a62;
  a75 = a75 + a77;
  a46 = a46 * a62;
  a75 = a75 + a46;
  a79 = a79 + a75;
  a46 = a22 * a79;
  a35 = a35 - a72;
  a35 = a35 + a60;
  a35 = a35 + a34;
  a35 = a35 + a75;
  a34 = a21 * a35;
  a46 = a46 - a34;
  a34 = a46 * a22;
  a60 = a22 * a35;
  a72 = a21 * a75;
  a60 = a60 - a72;
  a72 = a60 * a21;
  a34 = a34 - a72;
  a72 = a41 * a20;
  a62 = a41 * a1;
  a72 = a72 + a62;
  a41 = a41 * a15;
  a72 = a72 + a41;
  a72 = a72 + a71;
  a71 = a31 * a31;
  a41 = a71 * a29;
  a72 = a72 - a41;
  a41 = a34 * a72;
  a46 = a46 * a4;
  a60 = a60 * a32;
  a46 = a46 - a60;
  a20 = a20 * a47;
  a20 = a20 + a85;
  a1 = a47 * a1;
  a20 = a20 + a1;
  a47 = a47 * a15;
  a20 = a20 + a47;
  a47 = a71 * a30;
  a20 = a20 - a47;
  a47 = a46 * a20;
  a41 = a41 + a47;
  a53 = a53 - a41;
  a5 = a5 + a53;
  a41 = a89 * a49;
  a47 = a8 * a66;
  a41 = a41 - a47;
  a0 = a0 + a41;
  a0 = a0 - a86;
  a86 = a0 * a0;
  a8 = a8 * a49;
  a89 = a89 * a66;
  a8 = a8 + a89;
  a17 = a17 + a8;
  a17 = a17 - a92;
  a92 = a17 * a17;
  a86 = a86 + a92;
  a93 = a86 - a93;
  a93 = a93 - a95;
  a93 = a93 / a96;
  a96 = a59 * a93;
  a96 = a78 + a96;
  a95 = a96 * a0;
  a93 = a93 * a93;
  a48 = a48 - a93;
  a48 = cd_vsqrt(a48);
  a99 = a99 * a48;
  a99 = a59 * a99;
  a48 = a99 * a17;
  a95 = a95 + a48;
  a95 = a95 / a86;
  a48 = a78 * a95;
  a48 = a0 - a48;
  a96 = a96 * a17;
  a99 = a99 * a0;
  a96 = a96 - a99;
  a96 = a96 / a86;
  a86 = a78 * a96;
  a99 = a17 - a86;
  a93 = a99 * a0;
  a92 = a17 * a48;
  a93 = a93 - a92;
  a92 = a48 / a93;
  a104 = a95 * a104;
  a104 = a104 * a28;
  a104 = a104 * a106;
  a108 = a95 * a108;
  a104 = a104 - a108;
  a108 = a48 / a59;
  a89 = cd_splat(2.0) * a108;
  a89 = a89 * a111;
  a89 = a89 * a78;
  a89 = a89 * a112;
  a89 = a89 * a96;
  a66 = a31 * a8;
  a64 = a64 - a66;
  a66 = a92 * a64;
  a49 = a99 / a93;
  a31 = a31 * a41;
  a91 = a91 + a31;
  a31 = a49 * a91;
  a66 = a66 + a31;
  a89 = a89 * a66;
  a0 = a0 / a93;
  a64 = a0 * a64;
  a17 = a17 / a93;
  a91 = a17 * a91;
  a64 = a64 + a91;
  a89 = a89 * a64;
  a104 = a104 - a89;
  a89 = a108 * a111;
  a89 = a89 * a78;
  a89 = a89 * a112;
  a89 = a89 * a96;
  a91 = a64 * a64;
  a89 = a89 * a91;
  a104 = a104 + a89;
  a89 = a108 * a110;
  a28 = a89 * a28;
  a28 = a28 * a112;
  a104 = a104 + a28;
  a117 = a117 * a96;
  a104 = a104 + a117;
  a118 = a118 * a96;
  a104 = a104 + a118;
  a59 = a99 / a59;
  a119 = a119 * a59;
  a104 = a104 + a119;
  a121 = a121 * a59;
  a104 = a104 + a121;
  a122 = a122 * a96;
  a104 = a104 + a122;
  a78 = a95 * a78;
  a124 = a78 * a124;
  a104 = a104 - a124;
  a64 = a66 * a64;
  a64 = -a64;
  a64 = cd_splat(2.0) * a64;
  a124 = a112 * a59;
  a122 = a110 * a124;
  a121 = a64 * a122;
  a121 = a121 * a86;
  a104 = a104 - a121;
  a121 = a122 * a86;
  a121 = a121 * a91;
  a104 = a104 - a121;
  a121 = a108 * a112;
  a110 = a110 * a121;
  a119 = a78 * a91;
  a118 = a110 * a119;
  a104 = a104 - a118;
  a118 = a78 * a64;
  a117 = a110 * a118;
  a104 = a104 - a117;
  a124 = a111 * a124;
  a119 = a124 * a119;
  a104 = a104 - a119;
  a118 = a124 * a118;
  a104 = a104 - a118;
  a130 = a108 * a130;
  a104 = a104 - a130;
  a103 = a103 - a104;
  a104 = a92 * a103;
  a89 = a89 * a133;
  a134 = a59 * a134;
  a89 = a89 + a134;
  a135 = a59 * a135;
  a89 = a89 + a135;
  a66 = a66 * a66;
  a135 = a86 * a66;
  a134 = a135 * a122;
  a89 = a89 + a134;
  a111 = a111 * a121;
  a121 = a135 * a111;
  a89 = a89 - a121;
  a121 = a78 * a66;
  a134 = a110 * a121;
  a89 = a89 + a134;
  a134 = a124 * a121;
  a89 = a89 + a134;
  a89 = a89 - a130;
  a132 = a132 - a89;
  a89 = a0 * a132;
  a104 = a104 - a89;
  a95 = a95 * a95;
  a89 = a106 * a95;
  a130 = a107 * a89;
  a129 = a129 + a130;
  a89 = a89 * a140;
  a129 = a129 + a89;
  a96 = a96 * a96;
  a106 = a106 * a96;
  a107 = a107 * a106;
  a129 = a129 + a107;
  a140 = a140 * a106;
  a129 = a129 + a140;
  a95 = a95 * a138;
  a129 = a129 + a95;
  a96 = a96 * a138;
  a129 = a129 + a96;
  a122 = a78 * a122;
  a96 = cd_splat(2.0) * a122;
  a129 = a129 - a96;
  a78 = a78 * a111;
  a111 = cd_splat(2.0) * a78;
  a129 = a129 + a111;
  a110 = a86 * a110;
  a111 = cd_splat(2.0) * a110;
  a129 = a129 + a111;
  a86 = a86 * a124;
  a124 = cd_splat(2.0) * a86;
  a129 = a129 + a124;
  a108 = a108 * a108;
  a108 = a108 * a112;
  a124 = a127 * a108;
  a125 = a125 + a124;
  a108 = a108 * a98;
  a125 = a125 + a108;
  a59 = a59 * a59;
  a112 = a112 * a59;
  a127 = a127 * a112;
  a125 = a125 + a127;
  a98 = a98 * a112;
  a125 = a125 + a98;
  a129 = a129 + a125;
  a98 = a92 * a129;
  a78 = a78 - a122;
  a78 = a78 + a110;
  a78 = a78 + a86;
  a78 = a78 + a125;
  a86 = a0 * a78;
  a98 = a98 - a86;
  a86 = a98 * a92;
  a110 = a92 * a78;
  a122 = a0 * a125;
  a110 = a110 - a122;
  a122 = a110 * a0;
  a86 = a86 - a122;
  a122 = a48 * a64;
  a112 = a48 * a66;
  a122 = a122 + a112;
  a48 = a48 * a91;
  a122 = a122 + a48;
  a122 = a122 + a121;
  a121 = a71 * a41;
  a122 = a122 - a121;
  a121 = a86 * a122;
  a98 = a98 * a49;
  a110 = a110 * a17;
  a98 = a98 - a110;
  a64 = a64 * a99;
  a64 = a64 + a135;
  a66 = a99 * a66;
  a64 = a64 + a66;
  a99 = a99 * a91;
  a64 = a64 + a99;
  a71 = a71 * a8;
  a64 = a64 - a71;
  a71 = a98 * a64;
  a121 = a121 + a71;
  a104 = a104 - a121;
  a5 = a5 + a104;
  a121 = a27 + a34;
  a121 = a121 + a86;
  a71 = a5 / a121;
  a79 = a4 * a79;
  a99 = a32 * a35;
  a79 = a79 - a99;
  a22 = a79 * a22;
  a35 = a4 * a35;
  a75 = a32 * a75;
  a35 = a35 - a75;
  a21 = a35 * a21;
  a22 = a22 - a21;
  a129 = a49 * a129;
  a21 = a17 * a78;
  a129 = a129 - a21;
  a92 = a129 * a92;
  a78 = a49 * a78;
  a125 = a17 * a125;
  a78 = a78 - a125;
  a0 = a78 * a0;
  a92 = a92 - a0;
  a0 = a22 + a92;
  a0 = a0 / a121;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a97 = a97 + a16;
  a97 = a97 + a57;
  a52 = a4 * a52;
  a82 = a32 * a82;
  a52 = a52 - a82;
  a72 = a22 * a72;
  a79 = a79 * a4;
  a35 = a35 * a32;
  a79 = a79 - a35;
  a20 = a79 * a20;
  a72 = a72 + a20;
  a52 = a52 - a72;
  a97 = a97 + a52;
  a103 = a49 * a103;
  a132 = a17 * a132;
  a103 = a103 - a132;
  a122 = a92 * a122;
  a129 = a129 * a49;
  a78 = a78 * a17;
  a129 = a129 - a78;
  a64 = a129 * a64;
  a122 = a122 + a64;
  a103 = a103 - a122;
  a97 = a97 + a103;
  a122 = a0 * a5;
  a97 = a97 - a122;
  a27 = a27 + a79;
  a27 = a27 + a129;
  a122 = a0 * a0;
  a122 = a122 * a121;
  a27 = a27 - a122;
  a122 = a97 / a27;
  a79 = a29 * a79;
  a46 = a30 * a46;
  a79 = a79 - a46;
  a129 = a41 * a129;
  a98 = a8 * a98;
  a129 = a129 - a98;
  a98 = a79 + a129;
  a22 = a29 * a22;
  a34 = a30 * a34;
  a22 = a22 - a34;
  a92 = a41 * a92;
  a86 = a8 * a86;
  a92 = a92 - a86;
  a86 = a22 + a92;
  a86 = a86 / a121;
  a34 = a86 * a0;
  a34 = a34 * a121;
  a98 = a98 - a34;
  a98 = a98 / a27;
  a120 = a120 * a6;
  a120 = cd_vif0(a13, a120);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a120 = a120 - a13;
  a37 = a37 + a120;
  a52 = a29 * a52;
  a53 = a30 * a53;
  a52 = a52 - a53;
  a37 = a37 + a52;
  a103 = a41 * a103;
  a104 = a8 * a104;
  a103 = a103 - a104;
  a37 = a37 + a103;
  a5 = a86 * a5;
  a97 = a98 * a97;
  a5 = a5 + a97;
  a37 = a37 - a5;
  a79 = a79 * a29;
  a22 = a22 * a30;
  a79 = a79 - a22;
  a26 = a26 + a79;
  a129 = a129 * a41;
  a92 = a92 * a8;
  a129 = a129 - a92;
  a26 = a26 + a129;
  a129 = a86 * a86;
  a129 = a129 * a121;
  a121 = a98 * a98;
  a121 = a121 * a27;
  a129 = a129 + a121;
  a26 = a26 - a129;
  a37 = a37 / a26;
  a98 = a98 * a37;
  a122 = a122 - a98;
  a0 = a0 * a122;
  a86 = a86 * a37;
  a0 = a0 + a86;
  a71 = a71 - a0;
  a87 = a87 + a71;
  a87 = a2 * a87;
  a3 = a3 + a87;
  res[0][3] = a3;
  a128 = cd_splat(2.0) * a128;
  a113 = a113 + a128;
  a131 = cd_splat(2.0) * a131;
  a113 = a113 + a131;
  a113 = a113 + a122;
  a113 = a2 * a113;
  a25 = a25 + a113;
  res[0][4] = a25;
  a137 = cd_splat(2.0) * a137;
  a11 = a11 + a137;
  a141 = cd_splat(2.0) * a141;
  a11 = a11 + a141;
  a11 = a11 + a37;
  a2 = a2 * a11;
  a23 = a23 + a2;
  res[0][5] = a23;
}
static void two_arm_bar_RR_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65;
  a0 = arg[0][0];
  a1 = arg[0][2];
  a2 = cd_vcos(a1);
  a3 = arg[3][12];
  a4 = a2 * a3;
  a1 = cd_vsin(a1);
  a5 = arg[3][13];
  a6 = a1 * a5;
  a4 = a4 - a6;
  a6 = a0 + a4;
  a7 = arg[3][0];
  a6 = a6 - a7;
  a7 = arg[3][2];
  a8 = arg[3][3];
  a9 = a6 * a6;
  a10 = arg[0][1];
  a3 = a1 * a3;
  a5 = a2 * a5;
  a3 = a3 + a5;
  a5 = a10 + a3;
  a11 = arg[3][1];
  a5 = a5 - a11;
  a11 = a5 * a5;
  a9 = a9 + a11;
  a11 = a7 * a7;
  a12 = a9 - a11;
  a13 = a8 * a8;
  a12 = a12 - a13;
  a13 = cd_splat(2.0) * a7;
  a13 = a13 * a8;
  a12 = a12 / a13;
  a13 = a8 * a12;
  a13 = a7 + a13;
  a14 = a13 * a6;
  a15 = arg[3][16];
  a16 = cd_splat(1.0);
  a12 = a12 * a12;
  a12 = a16 - a12;
  a12 = cd_vsqrt(a12);
  a15 = a15 * a12;
  a15 = a8 * a15;
  a12 = a15 * a5;
  a14 = a14 + a12;
  a14 = a14 / a9;
  a12 = a7 * a14;
  a12 = a6 - a12;
  a13 = a13 * a5;
  a15 = a15 * a6;
  a13 = a13 - a15;
  a13 = a13 / a9;
  a9 = a7 * a13;
  a15 = a5 - a9;
  a17 = a15 * a6;
  a18 = a5 * a12;
  a17 = a17 - a18;
  a18 = a12 / a17;
  a19 = arg[1][0];
  a20 = arg[3][9];
  a21 = a14 * a20;
  a22 = arg[3][36];
  a21 = a21 * a22;
  a23 = arg[3][4];
  a21 = a21 * a23;
  a24 = arg[3][8];
  a25 = arg[3][37];
  a26 = a25 * a23;
  a26 = a24 * a26;
  a26 = a14 * a26;
  a21 = a21 - a26;
  a26 = a12 / a8;
  a27 = cd_splat(2.0) * a26;
  a28 = arg[3][10];
  a27 = a27 * a28;
  a27 = a27 * a7;
  a29 = arg[3][5];
  a27 = a27 * a29;
  a27 = a27 * a13;
  a30 = arg[0][3];
  a31 = arg[0][5];
  a32 = a31 * a3;
  a32 = a30 - a32;
  a33 = a18 * a32;
  a34 = a15 / a17;
  a35 = arg[0][4];
  a36 = a31 * a4;
  a36 = a35 + a36;
  a37 = a34 * a36;
  a33 = a33 + a37;
  a27 = a27 * a33;
  a6 = a6 / a17;
  a32 = a6 * a32;
  a5 = a5 / a17;
  a36 = a5 * a36;
  a32 = a32 + a36;
  a27 = a27 * a32;
  a21 = a21 - a27;
  a27 = a26 * a28;
  a27 = a27 * a7;
  a27 = a27 * a29;
  a27 = a27 * a13;
  a36 = a32 * a32;
  a27 = a27 * a36;
  a21 = a21 + a27;
  a27 = arg[3][11];
  a17 = a26 * a27;
  a37 = a17 * a22;
  a37 = a37 * a29;
  a21 = a21 + a37;
  a37 = a24 * a22;
  a37 = a37 * a23;
  a37 = a37 * a13;
  a21 = a21 + a37;
  a37 = a20 * a25;
  a37 = a37 * a23;
  a37 = a37 * a13;
  a21 = a21 + a37;
  a37 = a28 * a22;
  a37 = a37 * a29;
  a8 = a15 / a8;
  a37 = a37 * a8;
  a21 = a21 + a37;
  a37 = a27 * a25;
  a37 = a37 * a29;
  a37 = a37 * a8;
  a21 = a21 + a37;
  a37 = a22 * a7;
  a37 = a37 * a29;
  a37 = a37 * a13;
  a21 = a21 + a37;
  a7 = a14 * a7;
  a37 = a25 * a29;
  a38 = a7 * a37;
  a21 = a21 - a38;
  a32 = a33 * a32;
  a32 = -a32;
  a32 = cd_splat(2.0) * a32;
  a38 = a29 * a8;
  a39 = a27 * a38;
  a40 = a32 * a39;
  a40 = a40 * a9;
  a21 = a21 - a40;
  a40 = a39 * a9;
  a40 = a40 * a36;
  a21 = a21 - a40;
  a40 = a26 * a29;
  a41 = a27 * a40;
  a42 = a7 * a36;
  a43 = a41 * a42;
  a21 = a21 - a43;
  a43 = a7 * a32;
  a44 = a41 * a43;
  a21 = a21 - a44;
  a38 = a28 * a38;
  a42 = a38 * a42;
  a21 = a21 - a42;
  a43 = a38 * a43;
  a21 = a21 - a43;
  a43 = a28 * a37;
  a43 = a26 * a43;
  a21 = a21 - a43;
  a19 = a19 - a21;
  a21 = arg[3][6];
  a24 = a24 * a24;
  a14 = a14 * a14;
  a42 = a23 * a14;
  a44 = a24 * a42;
  a21 = a21 + a44;
  a20 = a20 * a20;
  a42 = a42 * a20;
  a21 = a21 + a42;
  a13 = a13 * a13;
  a23 = a23 * a13;
  a24 = a24 * a23;
  a21 = a21 + a24;
  a20 = a20 * a23;
  a21 = a21 + a20;
  a11 = a11 * a29;
  a14 = a14 * a11;
  a21 = a21 + a14;
  a13 = a13 * a11;
  a21 = a21 + a13;
  a13 = a7 * a39;
  a11 = cd_splat(2.0) * a13;
  a21 = a21 - a11;
  a40 = a28 * a40;
  a11 = a7 * a40;
  a14 = cd_splat(2.0) * a11;
  a21 = a21 + a14;
  a14 = a9 * a41;
  a20 = cd_splat(2.0) * a14;
  a21 = a21 + a20;
  a20 = a9 * a38;
  a23 = cd_splat(2.0) * a20;
  a21 = a21 + a23;
  a23 = arg[3][7];
  a24 = a28 * a28;
  a26 = a26 * a26;
  a26 = a26 * a29;
  a42 = a24 * a26;
  a23 = a23 + a42;
  a42 = a27 * a27;
  a26 = a26 * a42;
  a23 = a23 + a26;
  a26 = a8 * a8;
  a26 = a29 * a26;
  a24 = a24 * a26;
  a23 = a23 + a24;
  a42 = a42 * a26;
  a23 = a23 + a42;
  a21 = a21 + a23;
  a42 = arg[2][0];
  a26 = cd_splat(0.0);
  a24 = arg[4][0];
  a44 = arg[4][4];
  a45 = a2 * a44;
  a46 = arg[4][5];
  a47 = a1 * a46;
  a45 = a45 - a47;
  a47 = a0 + a45;
  a48 = arg[4][2];
  a47 = a47 - a48;
  a47 = a24 * a47;
  a48 = arg[4][1];
  a44 = a1 * a44;
  a46 = a2 * a46;
  a44 = a44 + a46;
  a46 = a10 + a44;
  a49 = arg[4][3];
  a46 = a46 - a49;
  a46 = a48 * a46;
  a47 = a47 + a46;
  a46 = -a47;
  a46 = cd_b2d(a26 < a46);
  a49 = arg[4][6];
  a49 = a49 * a47;
  a47 = arg[4][7];
  a50 = a31 * a44;
  a50 = a30 - a50;
  a50 = a24 * a50;
  a51 = a31 * a45;
  a51 = a35 + a51;
  a51 = a48 * a51;
  a50 = a50 + a51;
  a47 = a47 * a50;
  a49 = a49 + a47;
  a49 = -a49;
  a26 = cd_vfmax(a26, a49);
  a24 = a26 * a24;
  a49 = cd_vif0(a46, a24);
  a42 = a42 + a49;
  a49 = arg[3][34];
  a47 = a49 * a22;
  a42 = a42 + a47;
  a47 = a18 * a19;
  a50 = arg[1][1];
  a29 = a22 * a29;
  a17 = a17 * a29;
  a28 = a28 * a29;
  a28 = a8 * a28;
  a17 = a17 + a28;
  a27 = a27 * a37;
  a8 = a8 * a27;
  a17 = a17 + a8;
  a33 = a33 * a33;
  a9 = a9 * a33;
  a39 = a9 * a39;
  a17 = a17 + a39;
  a40 = a9 * a40;
  a17 = a17 - a40;
  a7 = a7 * a33;
  a41 = a41 * a7;
  a17 = a17 + a41;
  a38 = a38 * a7;
  a17 = a17 + a38;
  a17 = a17 - a43;
  a50 = a50 - a17;
  a17 = a6 * a50;
  a47 = a47 - a17;
  a17 = a18 * a21;
  a11 = a11 - a13;
  a11 = a11 + a14;
  a11 = a11 + a20;
  a11 = a11 + a23;
  a20 = a6 * a11;
  a17 = a17 - a20;
  a20 = a17 * a18;
  a14 = a18 * a11;
  a13 = a6 * a23;
  a14 = a14 - a13;
  a13 = a14 * a6;
  a20 = a20 - a13;
  a13 = a12 * a32;
  a43 = a12 * a33;
  a13 = a13 + a43;
  a12 = a12 * a36;
  a13 = a13 + a12;
  a13 = a13 + a7;
  a7 = a31 * a31;
  a12 = a7 * a4;
  a43 = a13 - a12;
  a38 = a20 * a43;
  a17 = a17 * a34;
  a14 = a14 * a5;
  a17 = a17 - a14;
  a32 = a32 * a15;
  a32 = a32 + a9;
  a33 = a15 * a33;
  a32 = a32 + a33;
  a15 = a15 * a36;
  a32 = a32 + a15;
  a15 = a7 * a3;
  a36 = a32 - a15;
  a33 = a17 * a36;
  a38 = a38 + a33;
  a47 = a47 - a38;
  a42 = a42 + a47;
  a38 = arg[3][29];
  a33 = a2 * a38;
  a9 = arg[3][30];
  a14 = a1 * a9;
  a33 = a33 - a14;
  a0 = a0 + a33;
  a14 = arg[3][17];
  a0 = a0 - a14;
  a14 = arg[3][19];
  a41 = arg[3][20];
  a40 = a0 * a0;
  a1 = a1 * a38;
  a2 = a2 * a9;
  a1 = a1 + a2;
  a10 = a10 + a1;
  a2 = arg[3][18];
  a10 = a10 - a2;
  a2 = a10 * a10;
  a40 = a40 + a2;
  a2 = a14 * a14;
  a9 = a40 - a2;
  a38 = a41 * a41;
  a9 = a9 - a38;
  a38 = cd_splat(2.0) * a14;
  a38 = a38 * a41;
  a9 = a9 / a38;
  a38 = a41 * a9;
  a38 = a14 + a38;
  a39 = a38 * a0;
  a8 = arg[3][33];
  a9 = a9 * a9;
  a16 = a16 - a9;
  a16 = cd_vsqrt(a16);
  a8 = a8 * a16;
  a8 = a41 * a8;
  a16 = a8 * a10;
  a39 = a39 + a16;
  a39 = a39 / a40;
  a16 = a14 * a39;
  a16 = a0 - a16;
  a38 = a38 * a10;
  a8 = a8 * a0;
  a38 = a38 - a8;
  a38 = a38 / a40;
  a40 = a14 * a38;
  a8 = a10 - a40;
  a9 = a8 * a0;
  a27 = a10 * a16;
  a9 = a9 - a27;
  a27 = a16 / a9;
  a37 = arg[1][2];
  a28 = arg[3][26];
  a29 = a39 * a28;
  a29 = a29 * a22;
  a51 = arg[3][21];
  a29 = a29 * a51;
  a52 = arg[3][25];
  a53 = a25 * a51;
  a53 = a52 * a53;
  a53 = a39 * a53;
  a29 = a29 - a53;
  a53 = a16 / a41;
  a54 = cd_splat(2.0) * a53;
  a55 = arg[3][27];
  a54 = a54 * a55;
  a54 = a54 * a14;
  a56 = arg[3][22];
  a54 = a54 * a56;
  a54 = a54 * a38;
  a57 = a31 * a1;
  a30 = a30 - a57;
  a57 = a27 * a30;
  a58 = a8 / a9;
  a31 = a31 * a33;
  a35 = a35 + a31;
  a31 = a58 * a35;
  a57 = a57 + a31;
  a54 = a54 * a57;
  a0 = a0 / a9;
  a30 = a0 * a30;
  a10 = a10 / a9;
  a35 = a10 * a35;
  a30 = a30 + a35;
  a54 = a54 * a30;
  a29 = a29 - a54;
  a54 = a53 * a55;
  a54 = a54 * a14;
  a54 = a54 * a56;
  a54 = a54 * a38;
  a35 = a30 * a30;
  a54 = a54 * a35;
  a29 = a29 + a54;
  a54 = arg[3][28];
  a9 = a53 * a54;
  a31 = a9 * a22;
  a31 = a31 * a56;
  a29 = a29 + a31;
  a31 = a52 * a22;
  a31 = a31 * a51;
  a31 = a31 * a38;
  a29 = a29 + a31;
  a31 = a28 * a25;
  a31 = a31 * a51;
  a31 = a31 * a38;
  a29 = a29 + a31;
  a31 = a55 * a22;
  a31 = a31 * a56;
  a41 = a8 / a41;
  a31 = a31 * a41;
  a29 = a29 + a31;
  a31 = a54 * a25;
  a31 = a31 * a56;
  a31 = a31 * a41;
  a29 = a29 + a31;
  a31 = a22 * a14;
  a31 = a31 * a56;
  a31 = a31 * a38;
  a29 = a29 + a31;
  a14 = a39 * a14;
  a31 = a25 * a56;
  a59 = a14 * a31;
  a29 = a29 - a59;
  a30 = a57 * a30;
  a30 = -a30;
  a30 = cd_splat(2.0) * a30;
  a59 = a56 * a41;
  a60 = a54 * a59;
  a61 = a30 * a60;
  a61 = a61 * a40;
  a29 = a29 - a61;
  a61 = a60 * a40;
  a61 = a61 * a35;
  a29 = a29 - a61;
  a61 = a53 * a56;
  a62 = a54 * a61;
  a63 = a14 * a35;
  a64 = a62 * a63;
  a29 = a29 - a64;
  a64 = a14 * a30;
  a65 = a62 * a64;
  a29 = a29 - a65;
  a59 = a55 * a59;
  a63 = a59 * a63;
  a29 = a29 - a63;
  a64 = a59 * a64;
  a29 = a29 - a64;
  a64 = a55 * a31;
  a64 = a53 * a64;
  a29 = a29 - a64;
  a37 = a37 - a29;
  a29 = a27 * a37;
  a63 = arg[1][3];
  a22 = a22 * a56;
  a9 = a9 * a22;
  a22 = a55 * a22;
  a22 = a41 * a22;
  a9 = a9 + a22;
  a31 = a54 * a31;
  a31 = a41 * a31;
  a9 = a9 + a31;
  a57 = a57 * a57;
  a31 = a40 * a57;
  a22 = a31 * a60;
  a9 = a9 + a22;
  a61 = a55 * a61;
  a22 = a31 * a61;
  a9 = a9 - a22;
  a22 = a14 * a57;
  a65 = a62 * a22;
  a9 = a9 + a65;
  a65 = a59 * a22;
  a9 = a9 + a65;
  a9 = a9 - a64;
  a63 = a63 - a9;
  a9 = a0 * a63;
  a29 = a29 - a9;
  a9 = arg[3][23];
  a52 = a52 * a52;
  a39 = a39 * a39;
  a64 = a51 * a39;
  a65 = a52 * a64;
  a9 = a9 + a65;
  a28 = a28 * a28;
  a64 = a64 * a28;
  a9 = a9 + a64;
  a38 = a38 * a38;
  a51 = a51 * a38;
  a52 = a52 * a51;
  a9 = a9 + a52;
  a28 = a28 * a51;
  a9 = a9 + a28;
  a2 = a2 * a56;
  a39 = a39 * a2;
  a9 = a9 + a39;
  a38 = a38 * a2;
  a9 = a9 + a38;
  a60 = a14 * a60;
  a38 = cd_splat(2.0) * a60;
  a9 = a9 - a38;
  a14 = a14 * a61;
  a61 = cd_splat(2.0) * a14;
  a9 = a9 + a61;
  a62 = a40 * a62;
  a61 = cd_splat(2.0) * a62;
  a9 = a9 + a61;
  a40 = a40 * a59;
  a59 = cd_splat(2.0) * a40;
  a9 = a9 + a59;
  a59 = arg[3][24];
  a55 = a55 * a55;
  a53 = a53 * a53;
  a53 = a53 * a56;
  a61 = a55 * a53;
  a59 = a59 + a61;
  a54 = a54 * a54;
  a53 = a53 * a54;
  a59 = a59 + a53;
  a41 = a41 * a41;
  a56 = a56 * a41;
  a55 = a55 * a56;
  a59 = a59 + a55;
  a54 = a54 * a56;
  a59 = a59 + a54;
  a9 = a9 + a59;
  a54 = a27 * a9;
  a14 = a14 - a60;
  a14 = a14 + a62;
  a14 = a14 + a40;
  a14 = a14 + a59;
  a40 = a0 * a14;
  a54 = a54 - a40;
  a40 = a54 * a27;
  a62 = a27 * a14;
  a60 = a0 * a59;
  a62 = a62 - a60;
  a60 = a62 * a0;
  a40 = a40 - a60;
  a60 = a16 * a30;
  a56 = a16 * a57;
  a60 = a60 + a56;
  a16 = a16 * a35;
  a60 = a60 + a16;
  a60 = a60 + a22;
  a22 = a7 * a33;
  a16 = a60 - a22;
  a56 = a40 * a16;
  a54 = a54 * a58;
  a62 = a62 * a10;
  a54 = a54 - a62;
  a30 = a30 * a8;
  a30 = a30 + a31;
  a57 = a8 * a57;
  a30 = a30 + a57;
  a8 = a8 * a35;
  a30 = a30 + a8;
  a7 = a7 * a1;
  a8 = a30 - a7;
  a35 = a54 * a8;
  a56 = a56 + a35;
  a29 = a29 - a56;
  a42 = a42 + a29;
  a56 = a49 + a20;
  a56 = a56 + a40;
  a35 = a42 / a56;
  a57 = a34 * a21;
  a31 = a5 * a11;
  a57 = a57 - a31;
  a31 = a57 * a18;
  a62 = a34 * a11;
  a55 = a5 * a23;
  a62 = a62 - a55;
  a55 = a62 * a6;
  a31 = a31 - a55;
  a55 = a58 * a9;
  a41 = a10 * a14;
  a55 = a55 - a41;
  a41 = a55 * a27;
  a53 = a58 * a14;
  a61 = a10 * a59;
  a53 = a53 - a61;
  a61 = a53 * a0;
  a41 = a41 - a61;
  a61 = a31 + a41;
  a61 = a61 / a56;
  a38 = arg[2][1];
  a26 = a26 * a48;
  a48 = cd_vif0(a46, a26);
  a38 = a38 + a48;
  a25 = a49 * a25;
  a38 = a38 + a25;
  a25 = a34 * a19;
  a48 = a5 * a50;
  a25 = a25 - a48;
  a43 = a31 * a43;
  a57 = a57 * a34;
  a62 = a62 * a5;
  a57 = a57 - a62;
  a36 = a57 * a36;
  a43 = a43 + a36;
  a25 = a25 - a43;
  a38 = a38 + a25;
  a43 = a58 * a37;
  a36 = a10 * a63;
  a43 = a43 - a36;
  a16 = a41 * a16;
  a55 = a55 * a58;
  a53 = a53 * a10;
  a55 = a55 - a53;
  a8 = a55 * a8;
  a16 = a16 + a8;
  a43 = a43 - a16;
  a38 = a38 + a43;
  a16 = a61 * a42;
  a38 = a38 - a16;
  a49 = a49 + a57;
  a49 = a49 + a55;
  a16 = a61 * a61;
  a16 = a16 * a56;
  a49 = a49 - a16;
  a16 = a38 / a49;
  a57 = a4 * a57;
  a17 = a3 * a17;
  a57 = a57 - a17;
  a55 = a33 * a55;
  a54 = a1 * a54;
  a55 = a55 - a54;
  a54 = a57 + a55;
  a31 = a4 * a31;
  a20 = a3 * a20;
  a31 = a31 - a20;
  a41 = a33 * a41;
  a40 = a1 * a40;
  a41 = a41 - a40;
  a40 = a31 + a41;
  a40 = a40 / a56;
  a20 = a40 * a61;
  a20 = a20 * a56;
  a54 = a54 - a20;
  a54 = a54 / a49;
  a20 = arg[2][2];
  a45 = a45 * a26;
  a45 = cd_vif0(a46, a45);
  a44 = a44 * a24;
  a46 = cd_vif0(a46, a44);
  a45 = a45 - a46;
  a20 = a20 + a45;
  a25 = a4 * a25;
  a47 = a3 * a47;
  a25 = a25 - a47;
  a20 = a20 + a25;
  a43 = a33 * a43;
  a29 = a1 * a29;
  a43 = a43 - a29;
  a20 = a20 + a43;
  a42 = a40 * a42;
  a38 = a54 * a38;
  a42 = a42 + a38;
  a20 = a20 - a42;
  a42 = arg[3][35];
  a57 = a57 * a4;
  a31 = a31 * a3;
  a57 = a57 - a31;
  a42 = a42 + a57;
  a55 = a55 * a33;
  a41 = a41 * a1;
  a55 = a55 - a41;
  a42 = a42 + a55;
  a55 = a40 * a40;
  a55 = a55 * a56;
  a56 = a54 * a54;
  a56 = a56 * a49;
  a55 = a55 + a56;
  a42 = a42 - a55;
  a20 = a20 / a42;
  a54 = a54 * a20;
  a16 = a16 - a54;
  a61 = a61 * a16;
  a40 = a40 * a20;
  a61 = a61 + a40;
  a35 = a35 - a61;
  a3 = a3 * a20;
  a3 = a35 - a3;
  a3 = a3 - a12;
  a3 = a3 + a13;
  a13 = a18 * a3;
  a4 = a4 * a20;
  a4 = a16 + a4;
  a4 = a4 - a15;
  a4 = a4 + a32;
  a32 = a34 * a4;
  a13 = a13 + a32;
  a21 = a21 * a13;
  a3 = a6 * a3;
  a4 = a5 * a4;
  a3 = a3 + a4;
  a4 = a11 * a3;
  a21 = a21 - a4;
  a19 = a19 - a21;
  a18 = a18 * a19;
  a11 = a11 * a13;
  a23 = a23 * a3;
  a11 = a11 - a23;
  a50 = a50 - a11;
  a6 = a6 * a50;
  a18 = a18 - a6;
  res[0][0] = a18;
  a34 = a34 * a19;
  a5 = a5 * a50;
  a34 = a34 - a5;
  res[0][1] = a34;
  a1 = a1 * a20;
  a35 = a35 - a1;
  a35 = a35 - a22;
  a35 = a35 + a60;
  a60 = a27 * a35;
  a33 = a33 * a20;
  a16 = a16 + a33;
  a16 = a16 - a7;
  a16 = a16 + a30;
  a30 = a58 * a16;
  a60 = a60 + a30;
  a9 = a9 * a60;
  a35 = a0 * a35;
  a16 = a10 * a16;
  a35 = a35 + a16;
  a16 = a14 * a35;
  a9 = a9 - a16;
  a37 = a37 - a9;
  a27 = a27 * a37;
  a14 = a14 * a60;
  a59 = a59 * a35;
  a14 = a14 - a59;
  a63 = a63 - a14;
  a0 = a0 * a63;
  a27 = a27 - a0;
  res[0][2] = a27;
  a58 = a58 * a37;
  a10 = a10 * a63;
  a58 = a58 - a10;
  res[0][3] = a58;
}
static void two_arm_bar_RR_crecord_v(const cdv* const* arg, cdv* const* res)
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
  a0 = arg[4][2];
  a1 = arg[4][3];
  a2 = arg[0][0];
  a3 = arg[0][2];
  a4 = cd_vcos(a3);
  a5 = arg[4][12];
  a6 = a4 * a5;
  a7 = cd_vsin(a3);
  a8 = arg[4][13];
  a9 = a7 * a8;
  a6 = a6 - a9;
  a9 = a2 + a6;
  a10 = arg[4][0];
  a11 = a9 - a10;
  a12 = a11 * a11;
  a13 = arg[0][1];
  a5 = a7 * a5;
  a8 = a4 * a8;
  a5 = a5 + a8;
  a8 = a13 + a5;
  a14 = arg[4][1];
  a15 = a8 - a14;
  a16 = a15 * a15;
  a12 = a12 + a16;
  a16 = a0 * a0;
  a17 = a12 - a16;
  a18 = a1 * a1;
  a17 = a17 - a18;
  a18 = cd_splat(2.0) * a0;
  a18 = a18 * a1;
  a17 = a17 / a18;
  a18 = a1 * a17;
  a18 = a0 + a18;
  a19 = a18 * a15;
  a20 = arg[4][16];
  a21 = cd_splat(1.0);
  a22 = a17 * a17;
  a22 = a21 - a22;
  a22 = cd_vsqrt(a22);
  a20 = a20 * a22;
  a22 = a1 * a20;
  a23 = a22 * a11;
  a19 = a19 - a23;
  a19 = a19 / a12;
  a18 = a18 * a11;
  a22 = a22 * a15;
  a18 = a18 + a22;
  a18 = a18 / a12;
  a12 = cd_vatan2(a19, a18);
  a22 = cd_splat(6.283185307179586);
  a23 = arg[1][0];
  a23 = a12 - a23;
  a24 = cd_splat(3.141592653589793);
  a23 = a23 + a24;
  a23 = a23 / a22;
  a23 = cd_vfloor(a23);
  a23 = a22 * a23;
  a12 = a12 - a23;
  res[0][0] = a12;
  a20 = cd_vatan2(a20, a17);
  a17 = arg[1][1];
  a17 = a20 - a17;
  a17 = a17 + a24;
  a17 = a17 / a22;
  a17 = cd_vfloor(a17);
  a17 = a22 * a17;
  a20 = a20 - a17;
  res[0][1] = a20;
  a17 = arg[4][19];
  a23 = arg[4][20];
  a25 = arg[4][29];
  a26 = a4 * a25;
  a27 = arg[4][30];
  a28 = a7 * a27;
  a26 = a26 - a28;
  a28 = a2 + a26;
  a29 = arg[4][17];
  a30 = a28 - a29;
  a31 = a30 * a30;
  a25 = a7 * a25;
  a27 = a4 * a27;
  a25 = a25 + a27;
  a27 = a13 + a25;
  a32 = arg[4][18];
  a33 = a27 - a32;
  a34 = a33 * a33;
  a31 = a31 + a34;
  a34 = a17 * a17;
  a35 = a31 - a34;
  a36 = a23 * a23;
  a35 = a35 - a36;
  a36 = cd_splat(2.0) * a17;
  a36 = a36 * a23;
  a35 = a35 / a36;
  a36 = a23 * a35;
  a36 = a17 + a36;
  a37 = a36 * a33;
  a38 = arg[4][33];
  a39 = a35 * a35;
  a21 = a21 - a39;
  a21 = cd_vsqrt(a21);
  a38 = a38 * a21;
  a21 = a23 * a38;
  a39 = a21 * a30;
  a37 = a37 - a39;
  a37 = a37 / a31;
  a36 = a36 * a30;
  a21 = a21 * a33;
  a36 = a36 + a21;
  a36 = a36 / a31;
  a31 = cd_vatan2(a37, a36);
  a21 = arg[1][2];
  a21 = a31 - a21;
  a21 = a21 + a24;
  a21 = a21 / a22;
  a21 = cd_vfloor(a21);
  a21 = a22 * a21;
  a31 = a31 - a21;
  res[0][2] = a31;
  a38 = cd_vatan2(a38, a35);
  a35 = arg[1][3];
  a35 = a38 - a35;
  a35 = a35 + a24;
  a35 = a35 / a22;
  a35 = cd_vfloor(a35);
  a22 = a22 * a35;
  a38 = a38 - a22;
  res[0][3] = a38;
  res[0][4] = a2;
  res[0][5] = a13;
  res[0][6] = a3;
  a3 = a0 * a18;
  a3 = a11 - a3;
  a22 = a0 * a19;
  a35 = a15 - a22;
  a24 = a35 * a11;
  a21 = a15 * a3;
  a24 = a24 - a21;
  a21 = a3 / a24;
  a39 = arg[0][3];
  a40 = arg[0][5];
  a41 = a40 * a5;
  a41 = a39 - a41;
  a42 = a21 * a41;
  a43 = a35 / a24;
  a44 = arg[0][4];
  a45 = a40 * a6;
  a45 = a44 + a45;
  a46 = a43 * a45;
  a42 = a42 + a46;
  res[0][7] = a42;
  a11 = a11 / a24;
  a41 = a11 * a41;
  a15 = a15 / a24;
  a45 = a15 * a45;
  a41 = a41 + a45;
  a45 = -a41;
  res[0][8] = a45;
  a45 = a17 * a36;
  a45 = a30 - a45;
  a24 = a17 * a37;
  a46 = a33 - a24;
  a47 = a46 * a30;
  a48 = a33 * a45;
  a47 = a47 - a48;
  a48 = a45 / a47;
  a49 = a40 * a25;
  a49 = a39 - a49;
  a50 = a48 * a49;
  a51 = a46 / a47;
  a52 = a40 * a26;
  a52 = a44 + a52;
  a53 = a51 * a52;
  a50 = a50 + a53;
  res[0][9] = a50;
  a30 = a30 / a47;
  a49 = a30 * a49;
  a33 = a33 / a47;
  a52 = a33 * a52;
  a49 = a49 + a52;
  a52 = -a49;
  res[0][10] = a52;
  res[0][11] = a39;
  res[0][12] = a44;
  res[0][13] = a40;
  a52 = arg[2][0];
  a47 = arg[4][9];
  a53 = a18 * a47;
  a54 = arg[4][36];
  a55 = a53 * a54;
  a56 = arg[4][4];
  a55 = a55 * a56;
  a57 = arg[4][8];
  a58 = arg[4][37];
  a59 = a58 * a56;
  a60 = a57 * a59;
  a61 = a18 * a60;
  a55 = a55 - a61;
  a61 = a3 / a1;
  a62 = cd_splat(2.0) * a61;
  a63 = arg[4][10];
  a62 = a62 * a63;
  a62 = a62 * a0;
  a64 = arg[4][5];
  a62 = a62 * a64;
  a62 = a62 * a19;
  a62 = a62 * a42;
  a62 = a62 * a41;
  a55 = a55 - a62;
  a62 = a61 * a63;
  a62 = a62 * a0;
  a62 = a62 * a64;
  a62 = a62 * a19;
  a65 = a41 * a41;
  a62 = a62 * a65;
  a55 = a55 + a62;
  a62 = arg[4][11];
  a66 = a61 * a62;
  a67 = a66 * a54;
  a67 = a67 * a64;
  a55 = a55 + a67;
  a67 = a57 * a54;
  a67 = a67 * a56;
  a67 = a67 * a19;
  a55 = a55 + a67;
  a67 = a47 * a58;
  a67 = a67 * a56;
  a67 = a67 * a19;
  a55 = a55 + a67;
  a67 = a63 * a54;
  a67 = a67 * a64;
  a68 = a35 / a1;
  a67 = a67 * a68;
  a55 = a55 + a67;
  a67 = a62 * a58;
  a67 = a67 * a64;
  a67 = a67 * a68;
  a55 = a55 + a67;
  a67 = a54 * a0;
  a67 = a67 * a64;
  a67 = a67 * a19;
  a55 = a55 + a67;
  a67 = a18 * a0;
  a69 = a58 * a64;
  a70 = a67 * a69;
  a55 = a55 - a70;
  a41 = a42 * a41;
  a70 = -a41;
  a70 = cd_splat(2.0) * a70;
  a71 = a64 * a68;
  a72 = a62 * a71;
  a73 = a70 * a72;
  a73 = a73 * a22;
  a55 = a55 - a73;
  a73 = a72 * a22;
  a73 = a73 * a65;
  a55 = a55 - a73;
  a73 = a61 * a64;
  a74 = a62 * a73;
  a75 = a67 * a65;
  a76 = a74 * a75;
  a55 = a55 - a76;
  a76 = a67 * a70;
  a77 = a74 * a76;
  a55 = a55 - a77;
  a71 = a63 * a71;
  a75 = a71 * a75;
  a55 = a55 - a75;
  a76 = a71 * a76;
  a55 = a55 - a76;
  a76 = a63 * a69;
  a75 = a61 * a76;
  a55 = a55 - a75;
  a52 = a52 - a55;
  a55 = arg[4][6];
  a77 = a57 * a57;
  a78 = a18 * a18;
  a79 = a56 * a78;
  a80 = a77 * a79;
  a81 = a55 + a80;
  a82 = a47 * a47;
  a79 = a79 * a82;
  a81 = a81 + a79;
  a83 = a19 * a19;
  a84 = a56 * a83;
  a77 = a77 * a84;
  a81 = a81 + a77;
  a82 = a82 * a84;
  a81 = a81 + a82;
  a16 = a16 * a64;
  a78 = a78 * a16;
  a81 = a81 + a78;
  a83 = a83 * a16;
  a81 = a81 + a83;
  a16 = a67 * a72;
  a84 = cd_splat(2.0) * a16;
  a81 = a81 - a84;
  a73 = a63 * a73;
  a84 = a67 * a73;
  a85 = cd_splat(2.0) * a84;
  a81 = a81 + a85;
  a85 = a22 * a74;
  a86 = cd_splat(2.0) * a85;
  a81 = a81 + a86;
  a86 = a22 * a71;
  a87 = cd_splat(2.0) * a86;
  a81 = a81 + a87;
  a87 = arg[4][7];
  a88 = a63 * a63;
  a89 = a61 * a61;
  a89 = a89 * a64;
  a90 = a88 * a89;
  a91 = a87 + a90;
  a92 = a62 * a62;
  a89 = a89 * a92;
  a91 = a91 + a89;
  a93 = a68 * a68;
  a93 = a64 * a93;
  a88 = a88 * a93;
  a91 = a91 + a88;
  a92 = a92 * a93;
  a91 = a91 + a92;
  a81 = a81 + a91;
  a93 = arg[3][0];
  a94 = cd_splat(0.0);
  a95 = arg[5][0];
  a96 = arg[5][4];
  a97 = a4 * a96;
  a98 = arg[5][5];
  a99 = a7 * a98;
  a97 = a97 - a99;
  a99 = a2 + a97;
  a100 = arg[5][2];
  a100 = a99 - a100;
  a100 = a95 * a100;
  a101 = arg[5][1];
  a7 = a7 * a96;
  a4 = a4 * a98;
  a7 = a7 + a4;
  a4 = a13 + a7;
  a98 = arg[5][3];
  a98 = a4 - a98;
  a98 = a101 * a98;
  a100 = a100 + a98;
  a98 = -a100;
  a96 = cd_b2d(a94 < a98);
  a102 = arg[5][6];
  a102 = a102 * a100;
  a100 = arg[5][7];
  a103 = a40 * a7;
  a103 = a39 - a103;
  a103 = a95 * a103;
  a104 = a40 * a97;
  a104 = a44 + a104;
  a104 = a101 * a104;
  a103 = a103 + a104;
  a100 = a100 * a103;
  a102 = a102 + a100;
  a102 = -a102;
  a102 = cd_vfmax(a94, a102);
  a95 = a102 * a95;
  a100 = cd_vif0(a96, a95);
  a93 = a93 + a100;
  a103 = arg[4][34];
  a104 = a103 * a54;
  a93 = a93 + a104;
  a104 = a21 * a52;
  a105 = arg[2][1];
  a106 = a54 * a64;
  a66 = a66 * a106;
  a63 = a63 * a106;
  a107 = a68 * a63;
  a66 = a66 + a107;
  a107 = a62 * a69;
  a108 = a68 * a107;
  a66 = a66 + a108;
  a42 = a42 * a42;
  a108 = a22 * a42;
  a109 = a108 * a72;
  a66 = a66 + a109;
  a109 = a108 * a73;
  a66 = a66 - a109;
  a109 = a67 * a42;
  a110 = a74 * a109;
  a66 = a66 + a110;
  a110 = a71 * a109;
  a66 = a66 + a110;
  a66 = a66 - a75;
  a105 = a105 - a66;
  a66 = a11 * a105;
  a104 = a104 - a66;
  a66 = a21 * a81;
  a75 = a84 - a16;
  a75 = a75 + a85;
  a75 = a75 + a86;
  a75 = a75 + a91;
  a110 = a11 * a75;
  a66 = a66 - a110;
  a110 = a66 * a21;
  a111 = a21 * a75;
  a112 = a11 * a91;
  a111 = a111 - a112;
  a112 = a111 * a11;
  a110 = a110 - a112;
  a112 = a3 * a70;
  a113 = a3 * a42;
  a112 = a112 + a113;
  a3 = a3 * a65;
  a112 = a112 + a3;
  a112 = a112 + a109;
  a40 = a40 * a40;
  a3 = a40 * a6;
  a113 = a112 - a3;
  a114 = a110 * a113;
  a66 = a66 * a43;
  a111 = a111 * a15;
  a66 = a66 - a111;
  a70 = a70 * a35;
  a70 = a70 + a108;
  a111 = a35 * a42;
  a70 = a70 + a111;
  a35 = a35 * a65;
  a70 = a70 + a35;
  a35 = a40 * a5;
  a111 = a70 - a35;
  a115 = a66 * a111;
  a114 = a114 + a115;
  a104 = a104 - a114;
  a93 = a93 + a104;
  a114 = arg[2][2];
  a115 = arg[4][26];
  a116 = a36 * a115;
  a117 = a116 * a54;
  a118 = arg[4][21];
  a117 = a117 * a118;
  a119 = arg[4][25];
  a120 = a58 * a118;
  a121 = a119 * a120;
  a122 = a36 * a121;
  a117 = a117 - a122;
  a122 = a45 / a23;
  a123 = cd_splat(2.0) * a122;
  a124 = arg[4][27];
  a123 = a123 * a124;
  a123 = a123 * a17;
  a125 = arg[4][22];
  a123 = a123 * a125;
  a123 = a123 * a37;
  a123 = a123 * a50;
  a123 = a123 * a49;
  a117 = a117 - a123;
  a123 = a122 * a124;
  a123 = a123 * a17;
  a123 = a123 * a125;
  a123 = a123 * a37;
  a126 = a49 * a49;
  a123 = a123 * a126;
  a117 = a117 + a123;
  a123 = arg[4][28];
  a127 = a122 * a123;
  a128 = a127 * a54;
  a128 = a128 * a125;
  a117 = a117 + a128;
  a128 = a119 * a54;
  a128 = a128 * a118;
  a128 = a128 * a37;
  a117 = a117 + a128;
  a128 = a115 * a58;
  a128 = a128 * a118;
  a128 = a128 * a37;
  a117 = a117 + a128;
  a128 = a124 * a54;
  a128 = a128 * a125;
  a129 = a46 / a23;
  a128 = a128 * a129;
  a117 = a117 + a128;
  a128 = a123 * a58;
  a128 = a128 * a125;
  a128 = a128 * a129;
  a117 = a117 + a128;
  a128 = a54 * a17;
  a128 = a128 * a125;
  a128 = a128 * a37;
  a117 = a117 + a128;
  a128 = a36 * a17;
  a130 = a58 * a125;
  a131 = a128 * a130;
  a117 = a117 - a131;
  a49 = a50 * a49;
  a131 = -a49;
  a131 = cd_splat(2.0) * a131;
  a132 = a125 * a129;
  a133 = a123 * a132;
  a134 = a131 * a133;
  a134 = a134 * a24;
  a117 = a117 - a134;
  a134 = a133 * a24;
  a134 = a134 * a126;
  a117 = a117 - a134;
  a134 = a122 * a125;
  a135 = a123 * a134;
  a136 = a128 * a126;
  a137 = a135 * a136;
  a117 = a117 - a137;
  a137 = a128 * a131;
  a138 = a135 * a137;
  a117 = a117 - a138;
  a132 = a124 * a132;
  a136 = a132 * a136;
  a117 = a117 - a136;
  a137 = a132 * a137;
  a117 = a117 - a137;
  a137 = a124 * a130;
  a136 = a122 * a137;
  a117 = a117 - a136;
  a114 = a114 - a117;
  a117 = a48 * a114;
  a138 = arg[2][3];
  a139 = a54 * a125;
  a127 = a127 * a139;
  a140 = a124 * a139;
  a141 = a129 * a140;
  a127 = a127 + a141;
  a141 = a123 * a130;
  a142 = a129 * a141;
  a127 = a127 + a142;
  a50 = a50 * a50;
  a142 = a24 * a50;
  a143 = a142 * a133;
  a127 = a127 + a143;
  a134 = a124 * a134;
  a143 = a142 * a134;
  a127 = a127 - a143;
  a143 = a128 * a50;
  a144 = a135 * a143;
  a127 = a127 + a144;
  a144 = a132 * a143;
  a127 = a127 + a144;
  a127 = a127 - a136;
  a138 = a138 - a127;
  a127 = a30 * a138;
  a117 = a117 - a127;
  a127 = arg[4][23];
  a136 = a119 * a119;
  a144 = a36 * a36;
  a145 = a118 * a144;
  a146 = a136 * a145;
  a147 = a127 + a146;
  a148 = a115 * a115;
  a145 = a145 * a148;
  a147 = a147 + a145;
  a149 = a37 * a37;
  a150 = a118 * a149;
  a136 = a136 * a150;
  a147 = a147 + a136;
  a148 = a148 * a150;
  a147 = a147 + a148;
  a34 = a34 * a125;
  a144 = a144 * a34;
  a147 = a147 + a144;
  a149 = a149 * a34;
  a147 = a147 + a149;
  a34 = a128 * a133;
  a150 = cd_splat(2.0) * a34;
  a147 = a147 - a150;
  a150 = a128 * a134;
  a151 = cd_splat(2.0) * a150;
  a147 = a147 + a151;
  a151 = a24 * a135;
  a152 = cd_splat(2.0) * a151;
  a147 = a147 + a152;
  a152 = a24 * a132;
  a153 = cd_splat(2.0) * a152;
  a147 = a147 + a153;
  a153 = arg[4][24];
  a124 = a124 * a124;
  a154 = a122 * a122;
  a154 = a154 * a125;
  a155 = a124 * a154;
  a156 = a153 + a155;
  a157 = a123 * a123;
  a154 = a154 * a157;
  a156 = a156 + a154;
  a158 = a129 * a129;
  a158 = a125 * a158;
  a124 = a124 * a158;
  a156 = a156 + a124;
  a157 = a157 * a158;
  a156 = a156 + a157;
  a147 = a147 + a156;
  a158 = a48 * a147;
  a159 = a150 - a34;
  a159 = a159 + a151;
  a159 = a159 + a152;
  a159 = a159 + a156;
  a160 = a30 * a159;
  a158 = a158 - a160;
  a160 = a158 * a48;
  a161 = a48 * a159;
  a162 = a30 * a156;
  a161 = a161 - a162;
  a162 = a161 * a30;
  a160 = a160 - a162;
  a162 = a45 * a131;
  a163 = a45 * a50;
  a162 = a162 + a163;
  a45 = a45 * a126;
  a162 = a162 + a45;
  a162 = a162 + a143;
  a45 = a40 * a26;
  a163 = a162 - a45;
  a164 = a160 * a163;
  a158 = a158 * a51;
  a161 = a161 * a33;
  a158 = a158 - a161;
  a131 = a131 * a46;
  a131 = a131 + a142;
  a161 = a46 * a50;
  a131 = a131 + a161;
  a46 = a46 * a126;
  a131 = a131 + a46;
  a46 = a40 * a25;
  a161 = a131 - a46;
  a165 = a158 * a161;
  a164 = a164 + a165;
  a117 = a117 - a164;
  a93 = a93 + a117;
  a164 = a103 + a110;
  a164 = a164 + a160;
  a165 = a93 / a164;
  a166 = a43 * a81;
  a167 = a15 * a75;
  a166 = a166 - a167;
  a167 = a166 * a21;
  a168 = a43 * a75;
  a169 = a15 * a91;
  a168 = a168 - a169;
  a169 = a168 * a11;
  a167 = a167 - a169;
  a169 = a51 * a147;
  a170 = a33 * a159;
  a169 = a169 - a170;
  a170 = a169 * a48;
  a171 = a51 * a159;
  a172 = a33 * a156;
  a171 = a171 - a172;
  a172 = a171 * a30;
  a170 = a170 - a172;
  a172 = a167 + a170;
  a172 = a172 / a164;
  a173 = arg[3][1];
  a102 = a102 * a101;
  a101 = cd_vif0(a96, a102);
  a173 = a173 + a101;
  a174 = a103 * a58;
  a173 = a173 + a174;
  a174 = a43 * a52;
  a175 = a15 * a105;
  a174 = a174 - a175;
  a113 = a167 * a113;
  a166 = a166 * a43;
  a168 = a168 * a15;
  a166 = a166 - a168;
  a111 = a166 * a111;
  a113 = a113 + a111;
  a174 = a174 - a113;
  a173 = a173 + a174;
  a113 = a51 * a114;
  a111 = a33 * a138;
  a113 = a113 - a111;
  a163 = a170 * a163;
  a169 = a169 * a51;
  a171 = a171 * a33;
  a169 = a169 - a171;
  a161 = a169 * a161;
  a163 = a163 + a161;
  a113 = a113 - a163;
  a173 = a173 + a113;
  a163 = a172 * a93;
  a173 = a173 - a163;
  a163 = a103 + a166;
  a163 = a163 + a169;
  a161 = a172 * a172;
  a161 = a161 * a164;
  a163 = a163 - a161;
  a161 = a173 / a163;
  a166 = a6 * a166;
  a66 = a5 * a66;
  a166 = a166 - a66;
  a169 = a26 * a169;
  a158 = a25 * a158;
  a169 = a169 - a158;
  a158 = a166 + a169;
  a167 = a6 * a167;
  a110 = a5 * a110;
  a167 = a167 - a110;
  a170 = a26 * a170;
  a160 = a25 * a160;
  a170 = a170 - a160;
  a160 = a167 + a170;
  a160 = a160 / a164;
  a110 = a160 * a172;
  a110 = a110 * a164;
  a158 = a158 - a110;
  a158 = a158 / a163;
  a110 = arg[3][2];
  a97 = a97 * a102;
  a97 = cd_vif0(a96, a97);
  a7 = a7 * a95;
  a96 = cd_vif0(a96, a7);
  a97 = a97 - a96;
  a110 = a110 + a97;
  a174 = a6 * a174;
  a104 = a5 * a104;
  a174 = a174 - a104;
  a110 = a110 + a174;
  a113 = a26 * a113;
  a117 = a25 * a117;
  a113 = a113 - a117;
  a110 = a110 + a113;
  a93 = a160 * a93;
  a173 = a158 * a173;
  a93 = a93 + a173;
  a110 = a110 - a93;
  a93 = arg[4][35];
  a166 = a166 * a6;
  a167 = a167 * a5;
  a166 = a166 - a167;
  a166 = a93 + a166;
  a169 = a169 * a26;
  a170 = a170 * a25;
  a169 = a169 - a170;
  a166 = a166 + a169;
  a169 = a160 * a160;
  a169 = a169 * a164;
  a164 = a158 * a158;
  a164 = a164 * a163;
  a169 = a169 + a164;
  a166 = a166 - a169;
  a110 = a110 / a166;
  a158 = a158 * a110;
  a161 = a161 - a158;
  a172 = a172 * a161;
  a160 = a160 * a110;
  a172 = a172 + a160;
  a165 = a165 - a172;
  a172 = a5 * a110;
  a172 = a165 - a172;
  a172 = a172 - a3;
  a172 = a172 + a112;
  a112 = a21 * a172;
  a3 = a6 * a110;
  a3 = a161 + a3;
  a3 = a3 - a35;
  a3 = a3 + a70;
  a70 = a43 * a3;
  a112 = a112 + a70;
  a81 = a81 * a112;
  a172 = a11 * a172;
  a3 = a15 * a3;
  a172 = a172 + a3;
  a3 = a75 * a172;
  a81 = a81 - a3;
  a52 = a52 - a81;
  a21 = a21 * a52;
  a75 = a75 * a112;
  a91 = a91 * a172;
  a75 = a75 - a91;
  a105 = a105 - a75;
  a11 = a11 * a105;
  a21 = a21 - a11;
  res[0][14] = a21;
  a43 = a43 * a52;
  a15 = a15 * a105;
  a43 = a43 - a15;
  res[0][15] = a43;
  a15 = a25 * a110;
  a165 = a165 - a15;
  a165 = a165 - a45;
  a165 = a165 + a162;
  a162 = a48 * a165;
  a110 = a26 * a110;
  a161 = a161 + a110;
  a161 = a161 - a46;
  a161 = a161 + a131;
  a131 = a51 * a161;
  a162 = a162 + a131;
  a147 = a147 * a162;
  a165 = a30 * a165;
  a161 = a33 * a161;
  a165 = a165 + a161;
  a161 = a159 * a165;
  a147 = a147 - a161;
  a114 = a114 - a147;
  a48 = a48 * a114;
  a159 = a159 * a162;
  a156 = a156 * a165;
  a159 = a159 - a156;
  a138 = a138 - a159;
  a30 = a30 * a138;
  a48 = a48 - a30;
  res[0][16] = a48;
  a51 = a51 * a114;
  a33 = a33 * a138;
  a51 = a51 - a33;
  res[0][17] = a51;
  a26 = a26 - a6;
  a6 = a26 * a26;
  a25 = a25 - a5;
  a5 = a25 * a25;
  a6 = a6 + a5;
  a6 = cd_vsqrt(a6);
  a26 = a26 / a6;
  a5 = a26 * a26;
  a25 = a25 / a6;
  a6 = a25 * a25;
  a33 = a5 + a6;
  a33 = a33 + a5;
  a33 = a33 + a6;
  a26 = a26 / a33;
  a48 = a26 * a48;
  a26 = a26 * a21;
  a25 = a25 / a33;
  a43 = a25 * a43;
  a26 = a26 + a43;
  a48 = a48 - a26;
  a25 = a25 * a51;
  a48 = a48 + a25;
  res[0][18] = a48;
  a48 = cd_splat(0.5);
  a25 = a48 * a103;
  a39 = a39 * a39;
  a44 = a44 * a44;
  a39 = a39 + a44;
  a25 = a25 * a39;
  a93 = a48 * a93;
  a93 = a93 * a40;
  a25 = a25 + a93;
  a2 = a54 * a2;
  a13 = a58 * a13;
  a2 = a2 + a13;
  a103 = a103 * a2;
  a25 = a25 - a103;
  a42 = a48 * a42;
  a55 = a55 * a42;
  a103 = a87 * a42;
  a55 = a55 + a103;
  a65 = a48 * a65;
  a103 = a87 * a65;
  a55 = a55 + a103;
  a87 = a87 * a41;
  a55 = a55 - a87;
  a74 = a108 * a74;
  a55 = a55 + a74;
  a108 = a108 * a71;
  a55 = a55 + a108;
  a80 = a80 * a42;
  a55 = a55 + a80;
  a79 = a79 * a42;
  a55 = a55 + a79;
  a77 = a77 * a42;
  a55 = a55 + a77;
  a82 = a82 * a42;
  a55 = a55 + a82;
  a78 = a78 * a42;
  a55 = a55 + a78;
  a83 = a83 * a42;
  a55 = a55 + a83;
  a72 = a72 * a109;
  a55 = a55 - a72;
  a16 = a16 * a41;
  a55 = a55 + a16;
  a73 = a73 * a109;
  a55 = a55 + a73;
  a84 = a84 * a41;
  a55 = a55 - a84;
  a85 = a85 * a41;
  a55 = a55 - a85;
  a86 = a86 * a41;
  a55 = a55 - a86;
  a86 = a90 * a42;
  a55 = a55 + a86;
  a86 = a90 * a65;
  a55 = a55 + a86;
  a90 = a90 * a41;
  a55 = a55 - a90;
  a90 = a89 * a42;
  a55 = a55 + a90;
  a90 = a89 * a65;
  a55 = a55 + a90;
  a89 = a89 * a41;
  a55 = a55 - a89;
  a89 = a88 * a42;
  a55 = a55 + a89;
  a89 = a88 * a65;
  a55 = a55 + a89;
  a88 = a88 * a41;
  a55 = a55 - a88;
  a42 = a92 * a42;
  a55 = a55 + a42;
  a65 = a92 * a65;
  a55 = a55 + a65;
  a92 = a92 * a41;
  a55 = a55 - a92;
  a25 = a25 + a55;
  a47 = a47 * a54;
  a47 = a47 * a56;
  a47 = a47 * a19;
  a18 = a18 * a57;
  a18 = a18 * a54;
  a18 = a18 * a56;
  a53 = a53 * a59;
  a18 = a18 + a53;
  a63 = a61 * a63;
  a18 = a18 + a63;
  a61 = a61 * a107;
  a18 = a18 + a61;
  a47 = a47 - a18;
  a62 = a62 * a54;
  a62 = a62 * a64;
  a62 = a62 * a68;
  a47 = a47 + a62;
  a62 = a10 * a54;
  a18 = a56 * a62;
  a47 = a47 - a18;
  a18 = a14 * a58;
  a56 = a56 * a18;
  a47 = a47 - a56;
  a62 = a64 * a62;
  a47 = a47 - a62;
  a64 = a64 * a18;
  a47 = a47 - a64;
  a19 = a19 * a60;
  a47 = a47 - a19;
  a68 = a68 * a76;
  a47 = a47 - a68;
  a67 = a67 * a106;
  a47 = a47 - a67;
  a22 = a22 * a69;
  a47 = a47 - a22;
  a25 = a25 + a47;
  a50 = a48 * a50;
  a127 = a127 * a50;
  a47 = a153 * a50;
  a127 = a127 + a47;
  a48 = a48 * a126;
  a126 = a153 * a48;
  a127 = a127 + a126;
  a153 = a153 * a49;
  a127 = a127 - a153;
  a135 = a142 * a135;
  a127 = a127 + a135;
  a142 = a142 * a132;
  a127 = a127 + a142;
  a146 = a146 * a50;
  a127 = a127 + a146;
  a145 = a145 * a50;
  a127 = a127 + a145;
  a136 = a136 * a50;
  a127 = a127 + a136;
  a148 = a148 * a50;
  a127 = a127 + a148;
  a144 = a144 * a50;
  a127 = a127 + a144;
  a149 = a149 * a50;
  a127 = a127 + a149;
  a133 = a133 * a143;
  a127 = a127 - a133;
  a34 = a34 * a49;
  a127 = a127 + a34;
  a134 = a134 * a143;
  a127 = a127 + a134;
  a150 = a150 * a49;
  a127 = a127 - a150;
  a151 = a151 * a49;
  a127 = a127 - a151;
  a152 = a152 * a49;
  a127 = a127 - a152;
  a152 = a155 * a50;
  a127 = a127 + a152;
  a152 = a155 * a48;
  a127 = a127 + a152;
  a155 = a155 * a49;
  a127 = a127 - a155;
  a155 = a154 * a50;
  a127 = a127 + a155;
  a155 = a154 * a48;
  a127 = a127 + a155;
  a154 = a154 * a49;
  a127 = a127 - a154;
  a154 = a124 * a50;
  a127 = a127 + a154;
  a154 = a124 * a48;
  a127 = a127 + a154;
  a124 = a124 * a49;
  a127 = a127 - a124;
  a50 = a157 * a50;
  a127 = a127 + a50;
  a48 = a157 * a48;
  a127 = a127 + a48;
  a157 = a157 * a49;
  a127 = a127 - a157;
  a25 = a25 + a127;
  a115 = a115 * a54;
  a115 = a115 * a118;
  a115 = a115 * a37;
  a36 = a36 * a119;
  a36 = a36 * a54;
  a36 = a36 * a118;
  a116 = a116 * a120;
  a36 = a36 + a116;
  a140 = a122 * a140;
  a36 = a36 + a140;
  a122 = a122 * a141;
  a36 = a36 + a122;
  a115 = a115 - a36;
  a123 = a123 * a54;
  a123 = a123 * a125;
  a123 = a123 * a129;
  a115 = a115 + a123;
  a54 = a29 * a54;
  a123 = a118 * a54;
  a115 = a115 - a123;
  a58 = a32 * a58;
  a118 = a118 * a58;
  a115 = a115 - a118;
  a54 = a125 * a54;
  a115 = a115 - a54;
  a125 = a125 * a58;
  a115 = a115 - a125;
  a37 = a37 * a121;
  a115 = a115 - a37;
  a129 = a129 * a137;
  a115 = a115 - a129;
  a128 = a128 * a139;
  a115 = a115 - a128;
  a24 = a24 * a130;
  a115 = a115 - a24;
  a25 = a25 + a115;
  res[0][19] = a25;
  a25 = cd_vcos(a12);
  a25 = a0 * a25;
  a10 = a10 + a25;
  a20 = a12 + a20;
  a25 = cd_vcos(a20);
  a25 = a1 * a25;
  a10 = a10 + a25;
  a10 = a10 - a9;
  a10 = a10 * a10;
  a12 = cd_vsin(a12);
  a0 = a0 * a12;
  a14 = a14 + a0;
  a20 = cd_vsin(a20);
  a1 = a1 * a20;
  a14 = a14 + a1;
  a14 = a14 - a8;
  a14 = a14 * a14;
  a10 = a10 + a14;
  a10 = cd_vsqrt(a10);
  a94 = cd_vfmax(a94, a10);
  a10 = cd_vcos(a31);
  a10 = a17 * a10;
  a29 = a29 + a10;
  a38 = a31 + a38;
  a10 = cd_vcos(a38);
  a10 = a23 * a10;
  a29 = a29 + a10;
  a29 = a29 - a28;
  a29 = a29 * a29;
  a31 = cd_vsin(a31);
  a17 = a17 * a31;
  a32 = a32 + a17;
  a38 = cd_vsin(a38);
  a23 = a23 * a38;
  a32 = a32 + a23;
  a32 = a32 - a27;
  a32 = a32 * a32;
  a29 = a29 + a32;
  a29 = cd_vsqrt(a29);
  a94 = cd_vfmax(a94, a29);
  res[0][20] = a94;
  res[0][21] = a9;
  res[0][22] = a8;
  res[0][23] = a28;
  res[0][24] = a27;
  res[0][25] = a100;
  res[0][26] = a101;
  res[0][27] = a99;
  res[0][28] = a4;
  res[0][29] = a98;
}
/* Lane kernels of two_arm_bar_control_batch.c (linked into the same library). */
void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_mic_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_aoc_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_oic_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_RR, scalar and batch (template derive/templates/run_common.c).
 * ------------------------------------------------------------------------------------------- */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define two_arm_bar_RR_NA 2
#define two_arm_bar_RR_NQ 7
#define two_arm_bar_RR_NZ 3
#define two_arm_bar_RR_NY (2 * 3)
#define two_arm_bar_RR_NL 1
#define two_arm_bar_RR_NP 38

static const int two_arm_bar_RR_rigid[2] = {1, 1};

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long two_arm_bar_RR_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 2; ++i) {
    if (two_arm_bar_RR_rigid[i]) {
      if (s2[i] != s2[i]) { *bad = i; return 3; }
      if (fabs(s2[i]) < sing_tol) { *bad = i; return 2; }
    }
  }
  for (i = 0; i < 7; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i])) return 1;
  return 0;
}

/* A step that turned NaN: an RK4 stage left the workspace or met a singularity inside the step.
 * Blame the rigid arm nearest its elbow singularity if it is near one (|s2| < 0.05): status 2;
 * else status 1. */
static long long two_arm_bar_RR_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 2; ++i)
    if (two_arm_bar_RR_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
  return status;
}

/* Summary metrics (manifest "metric_names", definitions: coopdyn.metrics) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s. */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real tau_arm[2];
  long long n, late, after, ieq_n, infl_n;
} two_arm_bar_RR_acc;

static void two_arm_bar_RR_acc_init(two_arm_bar_RR_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void two_arm_bar_RR_acc_row(two_arm_bar_RR_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 2, NQ = 7, NL = 1 };
  const casadi_real *mq = row0, *mf = row0 + 2 * NQ, *mt = mf + 2 * NA, *mres = mt + NL + 1;
  const casadi_real *mee = mres + 1, *mfc = mee + 2 * NA, *mpen = mfc + 4;
  const casadi_real *pose_des = row0 + 30, *ee_des = pose_des + 9, *t_des = ee_des + 2 * NA;
  const casadi_real *tau = t_des + 2 * NL + 2 * NA, *mqd = row0 + NQ, *vel_des = pose_des + 3, energy = mt[NL];
  casadi_real ex = pose_des[0] - mq[NQ - 3], ey = pose_des[1] - mq[NQ - 2], ephi = pose_des[2] - mq[NQ - 1];
  casadi_real pe = sqrt(ex * ex + ey * ey), fc = sqrt(mfc[0] * mfc[0] + mfc[1] * mfc[1]);
  int late = t >= mpar[2] - mpar[1], after = t >= mpar[0], i, j;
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
    casadi_real e = sqrt(dx * dx + dy * dy), g = sqrt(mf[2 * i] * mf[2 * i] + mf[2 * i + 1] * mf[2 * i + 1]);
    if (e > a->ee_max) a->ee_max = e;
    a->ee_sq += e * e;
    if (g > a->fg_max) a->fg_max = g;
  }
  if (*mpen > 0 && a->t_on != a->t_on) a->t_on = t;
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
  for (i = 0; i < 2 * NA; ++i) {
    if (fabs(tau[i]) > a->tau_max) a->tau_max = fabs(tau[i]);
    if (fabs(tau[i]) > a->tau_arm[i / 2]) a->tau_arm[i / 2] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_bar_RR_acc_finish(const two_arm_bar_RR_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 1 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < 2 * NA; ++i) if (sat_time[i] > st) st = sat_time[i];
  metrics[0] = a->pe_max; metrics[1] = a->n ? sqrt(a->pe_sq / a->n) : NAN; metrics[2] = deg * a->phi_max;
  metrics[3] = a->late ? a->y_late / a->late : NAN; metrics[4] = a->late ? deg * a->phi_late / a->late : NAN;
  metrics[5] = a->ee_max; metrics[6] = a->n ? sqrt(a->ee_sq / (a->n * NA)) : NAN;
  metrics[7] = a->fc_max; metrics[8] = a->late ? a->fc_late / a->late : NAN; metrics[9] = a->t_on;
  metrics[10] = a->after ? a->ie_max : 0.0; metrics[11] = a->after ? sqrt(a->ie_sq / (a->after * NL)) : 0.0;
  metrics[12] = a->ie_t; metrics[13] = a->ieq_max; metrics[14] = a->infl_n ? a->infl : NAN; metrics[15] = a->fg_max;
  metrics[16] = a->tau_max; metrics[17] = st; metrics[18] = a->res_max;
  metrics[19] = a->late ? a->v_late : NAN; metrics[20] = a->late ? deg * a->w_late : NAN;
  metrics[21] = a->n ? a->e_max : NAN; metrics[22] = a->e_last; metrics[23] = a->n ? deg * sqrt(a->phi_sq / a->n) : NAN;
  for (i = 0; i < NA; ++i) {
    metrics[24 + i] = a->tau_arm[i];
    metrics[24 + NA + i] = sat_time[2 * i] > sat_time[2 * i + 1] ? sat_time[2 * i] : sat_time[2 * i + 1];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RR with the mic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RR_mic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RR_mic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RR_mic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 38, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define two_arm_bar_RR_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RR_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RR_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_mic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RR_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) two_arm_bar_RR_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RR_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RR_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RR_blame_divergence(s2l, &bad);
          two_arm_bar_RR_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RR_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RR with the aoc law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RR_aoc_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RR_aoc_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RR_aoc_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 38, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define two_arm_bar_RR_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RR_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RR_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_aoc_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RR_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) two_arm_bar_RR_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RR_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RR_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RR_blame_divergence(s2l, &bad);
          two_arm_bar_RR_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RR_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RR with the oic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RR_oic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RR_oic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RR_oic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 38, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[2 * NA], q[NQ], qd[NQ], s2[NA], tau[2 * NA], tau_cmd[2 * NA];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[2 * NA];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[2 * NA], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[2 * NA][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < 2 * NA; ++i) {
        qref[i][l] = qref0[m * 2 * NA + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * 2 * NA + i] = 0;
      }
      for (i = 0; i < NL; ++i) t_int[i][l] = 0;
      for (i = 0; i < NP; ++i) P[i][l] = p[m * NP + i];
      for (i = 0; i < NCP; ++i) CP[i][l] = cp[m * NCP + i];
      for (i = 0; i < NPP; ++i) PP[i][l] = pp[m * NPP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = w_ext[m * 3 + i];
      any_meas |= measure[m] != 0;
    }
#define two_arm_bar_RR_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RR_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RR_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < 2 * NA; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < 2 * NA; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_oic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < 2 * NA; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < 2 * NA; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * 2 * NA + i];
            sat[i][l] = (c > tm || c < -tm) ? 1.0 : 0.0;
            any_sat |= sat[i][l] > 0;
            tau[i][l] = c > tm ? tm : (c < -tm ? -tm : c);
          }
          if (measure[m] && !any_sat) for (i = 0; i < NL; ++i) t_int[i][l] += t_err[i][l] * t_ctrl;
        }
        if (!n_active) break;
      }
      rec_now = k % every == 0 || k == n_steps;
      met_now = metrics && (k % n_sub == 0 || k == n_steps);
      if (rec_now || met_now) {
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RR_crecord_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          casadi_real *rw, *rw0;
          if (!active[l]) continue;
          rw = rw0 = rec && rec_now ? rec + (m * rec_rows + r[l]) * NREC : rowbuf;
          for (i = 0; i < NPLANT; ++i) *rw++ = row[i][l];
          for (i = 0; i < 3; ++i) *rw++ = pose_des[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_v[i][l];
          for (i = 0; i < 3; ++i) *rw++ = path_a[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = ee_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = t_des[i][l];
          for (i = 0; i < NL; ++i) *rw++ = measure[m] ? t_meas[i][l] : NAN;
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = tau[i][l];
          for (i = 0; i < 2 * NA; ++i) *rw++ = sat[i][l];
          if (rec_now) {
            if (rec) rec_t[m * rec_rows + r[l]] = t;
            ++r[l];
          }
          if (met_now) two_arm_bar_RR_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RR_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RR_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RR_blame_divergence(s2l, &bad);
          two_arm_bar_RR_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RR_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of two_arm_bar_RR (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 6 minimal-state values, NR = 4 reference angles,
 * NQ = 7 coordinates, NS = 2 elbow sines, NT = 4 torques, 3 wrench values,
 * NP = 38 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as two_arm_bar_RR_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} two_arm_bar_RR_stepper_t;

CASADI_SYMBOL_EXPORT long long two_arm_bar_RR_stepper_sizes(long long* out)
{
  out[0] = sizeof(two_arm_bar_RR_stepper_t); out[1] = 6; out[2] = 4; out[3] = 7; out[4] = 2;
  out[5] = 4; out[6] = 38; out[7] = 8; out[8] = 31; out[9] = 30;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of two_arm_bar_RR over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what two_arm_bar_RR_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long two_arm_bar_RR_stepper_init_v(two_arm_bar_RR_stepper_t* c)
{
  enum { W = CD_LANES, NY = 6, NR = 4, NQ = 7, NS = 2, NP = 38 };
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
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RR_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = two_arm_bar_RR_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long two_arm_bar_RR_stepper_step_v(two_arm_bar_RR_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 6, NR = 4, NQ = 7, NS = 2, NT = 4, NP = 38,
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
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RR_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = two_arm_bar_RR_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = two_arm_bar_RR_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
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

/* As two_arm_bar_RR_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void two_arm_bar_RR_stepper_observe_v(two_arm_bar_RR_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 6, NR = 4, NT = 4, NP = 38, NWP = 8, NROW = 30 };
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
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RR_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the mic law for every running member of a two_arm_bar_RR stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RR_fmeas), the law (two_arm_bar_mic) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RR_mic_sample_v(two_arm_bar_RR_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
         NF = 4, NEE = 4, NCP = 11, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      two_arm_bar_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      two_arm_bar_RR_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      two_arm_bar_mic_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; two_arm_bar_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the aoc law for every running member of a two_arm_bar_RR stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RR_fmeas), the law (two_arm_bar_aoc) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RR_aoc_sample_v(two_arm_bar_RR_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
         NF = 4, NEE = 4, NCP = 11, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      two_arm_bar_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      two_arm_bar_RR_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      two_arm_bar_aoc_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; two_arm_bar_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the oic law for every running member of a two_arm_bar_RR stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RR_fmeas), the law (two_arm_bar_oic) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RR_oic_sample_v(two_arm_bar_RR_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
         NF = 4, NEE = 4, NCP = 11, NPP = 7 };
  long long m0;
  for (m0 = 0; m0 < c->n_mem; m0 += W) {
    cdv tv, y[NY], q[NQ], qd[NQ], tau[NT], P[NP], WP[NWP], WX[3], TI[NL], CP[NCP], PP[NPP];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv tau_cmd[NT], t_cmd[NL], td[NL], t_meas[NL], te[NL], F_cmd[NF], pd[3], ee[NEE], px[3], pv[3], pa[3];
    int l, i, any = 0;
    for (i = 0; i < NCP; ++i) CP[i] = cd_splat(cp[i]);
    for (i = 0; i < NPP; ++i) PP[i] = cd_splat(pp[i]);
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < c->n_mem ? m0 + l : c->n_mem - 1;
      any |= m0 + l < c->n_mem && !c->status[m];
      tv[l] = c->t[m];
      for (i = 0; i < NY; ++i) y[i][l] = c->y[m * NY + i];
      for (i = 0; i < NQ; ++i) { q[i][l] = c->q[m * NQ + i]; qd[i][l] = c->qd[m * NQ + i]; }
      for (i = 0; i < NT; ++i) tau[i][l] = c->tau[m * NT + i];
      for (i = 0; i < NP; ++i) P[i][l] = c->p[m * NP + i];
      for (i = 0; i < NWP; ++i) WP[i][l] = c->wp[m * NWP + i];
      for (i = 0; i < 3; ++i) WX[i][l] = c->w_ext[m * 3 + i];
      for (i = 0; i < NL; ++i) TI[i][l] = t_int[m * NL + i];
    }
    if (!any) continue;
    { const cdv* a[3] = {q + NQ - 3, qd + NQ - 3, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
      two_arm_bar_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      two_arm_bar_RR_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, TI, P, CP, PP};
      cdv* o[8] = {tau_cmd, t_cmd, td, t_meas, te, F_cmd, pd, ee};
      two_arm_bar_oic_v(a, o); }
    { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {px, pv, pa}; two_arm_bar_path_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = m0 + l;
      if (c->status[m]) continue;
      for (i = 0; i < NT; ++i) law_tau[m * NT + i] = tau_cmd[i][l];
      for (i = 0; i < NL; ++i) { t_des[m * NL + i] = td[i][l]; t_err[m * NL + i] = te[i][l]; }
      for (i = 0; i < NEE; ++i) ee_des[m * NEE + i] = ee[i][l];
      for (i = 0; i < 3; ++i) { pose_des[m * 3 + i] = px[i][l]; vel_des[m * 3 + i] = pv[i][l]; }
    }
  }
}

CASADI_SYMBOL_EXPORT int two_arm_bar_RR_batch_lanes(void) { return CD_LANES; }
