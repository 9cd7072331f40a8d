/* coopdyn generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps RR.
 * inputs hash 460fbcd1157f746e; `make generate` rebuilds it from derive/ and the system file. */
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
  a12 = arg[2][23];
  a10 = arg[2][24];
  a17 = arg[2][33];
  a19 = a4 * a17;
  a20 = arg[2][34];
  a21 = a7 * a20;
  a19 = a19 - a21;
  a21 = a2 + a19;
  a22 = arg[2][21];
  a21 = a21 - a22;
  a22 = a21 * a21;
  a7 = a7 * a17;
  a4 = a4 * a20;
  a7 = a7 + a4;
  a4 = a11 + a7;
  a20 = arg[2][22];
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
  a24 = arg[2][37];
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
  cdv a160, a161, a162, a163, a164, a165, a166, a167;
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
  a27 = arg[3][42];
  a28 = arg[3][44];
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
  a57 = arg[3][45];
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
  a75 = a64 * a63;
  a75 = -a75;
  a75 = cd_splat(2.0) * a75;
  a76 = a62 * a70;
  a77 = a60 * a76;
  a78 = a75 * a77;
  a78 = a78 * a37;
  a54 = a54 - a78;
  a78 = a77 * a37;
  a78 = a78 * a66;
  a54 = a54 - a78;
  a78 = a59 * a62;
  a79 = a60 * a78;
  a80 = a73 * a66;
  a81 = a79 * a80;
  a54 = a54 - a81;
  a81 = a73 * a75;
  a82 = a79 * a81;
  a54 = a54 - a82;
  a76 = a61 * a76;
  a80 = a76 * a80;
  a54 = a54 - a80;
  a81 = a76 * a81;
  a54 = a54 - a81;
  a81 = a61 * a74;
  a80 = a59 * a81;
  a54 = a54 - a80;
  a82 = arg[3][17];
  a83 = a82 * a64;
  a54 = a54 + a83;
  a54 = a52 - a54;
  a83 = a51 * a54;
  a84 = arg[1][1];
  a85 = a28 * a62;
  a50 = a50 * a85;
  a86 = a61 * a85;
  a87 = a70 * a86;
  a50 = a50 + a87;
  a87 = a60 * a74;
  a88 = a70 * a87;
  a50 = a50 + a88;
  a64 = a64 * a64;
  a88 = a37 * a64;
  a89 = a88 * a77;
  a50 = a50 + a89;
  a78 = a61 * a78;
  a89 = a88 * a78;
  a50 = a50 - a89;
  a89 = a73 * a64;
  a90 = a79 * a89;
  a50 = a50 + a90;
  a90 = a76 * a89;
  a50 = a50 + a90;
  a50 = a50 - a80;
  a80 = arg[3][18];
  a63 = a80 * a63;
  a50 = a50 - a63;
  a50 = a84 - a50;
  a63 = a33 * a50;
  a83 = a83 - a63;
  a63 = arg[3][6];
  a56 = a56 * a56;
  a46 = a46 * a46;
  a90 = a55 * a46;
  a91 = a56 * a90;
  a91 = a63 + a91;
  a92 = a53 * a53;
  a90 = a90 * a92;
  a91 = a91 + a90;
  a45 = a45 * a45;
  a90 = a55 * a45;
  a93 = a56 * a90;
  a91 = a91 + a93;
  a90 = a92 * a90;
  a91 = a91 + a90;
  a90 = a41 * a62;
  a46 = a46 * a90;
  a91 = a91 + a46;
  a45 = a45 * a90;
  a91 = a91 + a45;
  a77 = a73 * a77;
  a45 = cd_splat(2.0) * a77;
  a91 = a91 - a45;
  a73 = a73 * a78;
  a78 = cd_splat(2.0) * a73;
  a91 = a91 + a78;
  a79 = a37 * a79;
  a78 = cd_splat(2.0) * a79;
  a91 = a91 + a78;
  a37 = a37 * a76;
  a76 = cd_splat(2.0) * a37;
  a91 = a91 + a76;
  a76 = arg[3][7];
  a78 = a61 * a61;
  a59 = a59 * a59;
  a59 = a59 * a62;
  a45 = a78 * a59;
  a45 = a76 + a45;
  a46 = a60 * a60;
  a59 = a59 * a46;
  a45 = a45 + a59;
  a70 = a70 * a70;
  a70 = a62 * a70;
  a59 = a78 * a70;
  a45 = a45 + a59;
  a70 = a46 * a70;
  a45 = a45 + a70;
  a91 = a91 + a45;
  a70 = arg[3][19];
  a91 = a91 + a70;
  a59 = a51 * a91;
  a73 = a73 - a77;
  a73 = a73 + a79;
  a73 = a73 + a37;
  a73 = a73 + a45;
  a37 = a33 * a73;
  a59 = a59 - a37;
  a37 = a59 * a51;
  a79 = a51 * a73;
  a77 = arg[3][20];
  a45 = a45 + a77;
  a93 = a33 * a45;
  a79 = a79 - a93;
  a93 = a79 * a33;
  a37 = a37 - a93;
  a93 = a49 * a75;
  a94 = a49 * a64;
  a93 = a93 + a94;
  a49 = a49 * a66;
  a93 = a93 + a49;
  a93 = a93 + a89;
  a89 = a23 * a23;
  a49 = a89 * a31;
  a93 = a93 - a49;
  a49 = a37 * a93;
  a59 = a59 * a65;
  a79 = a79 * a39;
  a59 = a59 - a79;
  a75 = a75 * a42;
  a75 = a75 + a88;
  a64 = a42 * a64;
  a75 = a75 + a64;
  a42 = a42 * a66;
  a75 = a75 + a42;
  a42 = a89 * a38;
  a75 = a75 - a42;
  a42 = a59 * a75;
  a49 = a49 + a42;
  a83 = a83 - a49;
  a26 = a26 + a83;
  a49 = arg[3][33];
  a42 = a9 * a49;
  a66 = arg[3][34];
  a64 = a12 * a66;
  a42 = a42 - a64;
  a64 = a0 + a42;
  a88 = arg[3][21];
  a64 = a64 - a88;
  a79 = arg[3][23];
  a94 = arg[3][24];
  a95 = a64 * a64;
  a12 = a12 * a49;
  a9 = a9 * a66;
  a12 = a12 + a9;
  a9 = a17 + a12;
  a96 = arg[3][22];
  a9 = a9 - a96;
  a97 = a9 * a9;
  a95 = a95 + a97;
  a97 = a79 * a79;
  a98 = a95 - a97;
  a99 = a94 * a94;
  a98 = a98 - a99;
  a100 = cd_splat(2.0) * a79;
  a100 = a100 * a94;
  a98 = a98 / a100;
  a101 = a94 * a98;
  a101 = a79 + a101;
  a102 = a101 * a64;
  a103 = arg[3][37];
  a98 = a98 * a98;
  a98 = a48 - a98;
  a98 = cd_vsqrt(a98);
  a98 = a103 * a98;
  a98 = a94 * a98;
  a104 = a98 * a9;
  a102 = a102 + a104;
  a102 = a102 / a95;
  a104 = a79 * a102;
  a104 = a64 - a104;
  a101 = a101 * a9;
  a98 = a98 * a64;
  a101 = a101 - a98;
  a101 = a101 / a95;
  a95 = a79 * a101;
  a98 = a9 - a95;
  a105 = a98 * a64;
  a106 = a9 * a104;
  a105 = a105 - a106;
  a106 = a104 / a105;
  a107 = arg[1][2];
  a108 = arg[3][30];
  a109 = a102 * a108;
  a109 = a109 * a28;
  a110 = arg[3][25];
  a109 = a109 * a110;
  a111 = arg[3][29];
  a112 = a57 * a110;
  a112 = a111 * a112;
  a113 = a102 * a112;
  a109 = a109 - a113;
  a113 = a104 / a94;
  a114 = cd_splat(2.0) * a113;
  a115 = arg[3][31];
  a114 = a114 * a115;
  a114 = a114 * a79;
  a116 = arg[3][26];
  a114 = a114 * a116;
  a114 = a114 * a101;
  a117 = a23 * a12;
  a117 = a3 - a117;
  a118 = a106 * a117;
  a119 = a98 / a105;
  a120 = a23 * a42;
  a120 = a25 + a120;
  a121 = a119 * a120;
  a118 = a118 + a121;
  a114 = a114 * a118;
  a64 = a64 / a105;
  a117 = a64 * a117;
  a9 = a9 / a105;
  a120 = a9 * a120;
  a117 = a117 + a120;
  a114 = a114 * a117;
  a109 = a109 - a114;
  a114 = a113 * a115;
  a114 = a114 * a79;
  a114 = a114 * a116;
  a114 = a114 * a101;
  a120 = a117 * a117;
  a114 = a114 * a120;
  a109 = a109 + a114;
  a114 = arg[3][32];
  a105 = a113 * a114;
  a121 = a105 * a28;
  a121 = a121 * a116;
  a109 = a109 + a121;
  a121 = a111 * a28;
  a121 = a121 * a110;
  a122 = a121 * a101;
  a109 = a109 + a122;
  a122 = a108 * a57;
  a122 = a122 * a110;
  a123 = a122 * a101;
  a109 = a109 + a123;
  a123 = a115 * a28;
  a123 = a123 * a116;
  a124 = a98 / a94;
  a125 = a123 * a124;
  a109 = a109 + a125;
  a125 = a114 * a57;
  a125 = a125 * a116;
  a126 = a125 * a124;
  a109 = a109 + a126;
  a126 = a28 * a79;
  a126 = a126 * a116;
  a127 = a126 * a101;
  a109 = a109 + a127;
  a127 = a102 * a79;
  a128 = a57 * a116;
  a129 = a127 * a128;
  a109 = a109 - a129;
  a129 = a118 * a117;
  a129 = -a129;
  a129 = cd_splat(2.0) * a129;
  a130 = a116 * a124;
  a131 = a114 * a130;
  a132 = a129 * a131;
  a132 = a132 * a95;
  a109 = a109 - a132;
  a132 = a131 * a95;
  a132 = a132 * a120;
  a109 = a109 - a132;
  a132 = a113 * a116;
  a133 = a114 * a132;
  a134 = a127 * a120;
  a135 = a133 * a134;
  a109 = a109 - a135;
  a135 = a127 * a129;
  a136 = a133 * a135;
  a109 = a109 - a136;
  a130 = a115 * a130;
  a134 = a130 * a134;
  a109 = a109 - a134;
  a135 = a130 * a135;
  a109 = a109 - a135;
  a135 = a115 * a128;
  a134 = a113 * a135;
  a109 = a109 - a134;
  a136 = arg[3][38];
  a137 = a136 * a118;
  a109 = a109 + a137;
  a109 = a107 - a109;
  a137 = a106 * a109;
  a138 = arg[1][3];
  a139 = a28 * a116;
  a105 = a105 * a139;
  a140 = a115 * a139;
  a141 = a124 * a140;
  a105 = a105 + a141;
  a141 = a114 * a128;
  a142 = a124 * a141;
  a105 = a105 + a142;
  a118 = a118 * a118;
  a142 = a95 * a118;
  a143 = a142 * a131;
  a105 = a105 + a143;
  a132 = a115 * a132;
  a143 = a142 * a132;
  a105 = a105 - a143;
  a143 = a127 * a118;
  a144 = a133 * a143;
  a105 = a105 + a144;
  a144 = a130 * a143;
  a105 = a105 + a144;
  a105 = a105 - a134;
  a134 = arg[3][39];
  a117 = a134 * a117;
  a105 = a105 - a117;
  a105 = a138 - a105;
  a117 = a64 * a105;
  a137 = a137 - a117;
  a117 = arg[3][27];
  a111 = a111 * a111;
  a102 = a102 * a102;
  a144 = a110 * a102;
  a145 = a111 * a144;
  a145 = a117 + a145;
  a146 = a108 * a108;
  a144 = a144 * a146;
  a145 = a145 + a144;
  a101 = a101 * a101;
  a144 = a110 * a101;
  a147 = a111 * a144;
  a145 = a145 + a147;
  a144 = a146 * a144;
  a145 = a145 + a144;
  a144 = a97 * a116;
  a102 = a102 * a144;
  a145 = a145 + a102;
  a101 = a101 * a144;
  a145 = a145 + a101;
  a131 = a127 * a131;
  a101 = cd_splat(2.0) * a131;
  a145 = a145 - a101;
  a127 = a127 * a132;
  a132 = cd_splat(2.0) * a127;
  a145 = a145 + a132;
  a133 = a95 * a133;
  a132 = cd_splat(2.0) * a133;
  a145 = a145 + a132;
  a95 = a95 * a130;
  a130 = cd_splat(2.0) * a95;
  a145 = a145 + a130;
  a130 = arg[3][28];
  a132 = a115 * a115;
  a113 = a113 * a113;
  a113 = a113 * a116;
  a101 = a132 * a113;
  a101 = a130 + a101;
  a102 = a114 * a114;
  a113 = a113 * a102;
  a101 = a101 + a113;
  a124 = a124 * a124;
  a124 = a116 * a124;
  a113 = a132 * a124;
  a101 = a101 + a113;
  a124 = a102 * a124;
  a101 = a101 + a124;
  a145 = a145 + a101;
  a124 = arg[3][40];
  a145 = a145 + a124;
  a113 = a106 * a145;
  a127 = a127 - a131;
  a127 = a127 + a133;
  a127 = a127 + a95;
  a127 = a127 + a101;
  a95 = a64 * a127;
  a113 = a113 - a95;
  a95 = a113 * a106;
  a133 = a106 * a127;
  a131 = arg[3][41];
  a101 = a101 + a131;
  a147 = a64 * a101;
  a133 = a133 - a147;
  a147 = a133 * a64;
  a95 = a95 - a147;
  a147 = a104 * a129;
  a148 = a104 * a118;
  a147 = a147 + a148;
  a104 = a104 * a120;
  a147 = a147 + a104;
  a147 = a147 + a143;
  a143 = a89 * a42;
  a147 = a147 - a143;
  a143 = a95 * a147;
  a113 = a113 * a119;
  a133 = a133 * a9;
  a113 = a113 - a133;
  a129 = a129 * a98;
  a129 = a129 + a142;
  a118 = a98 * a118;
  a129 = a129 + a118;
  a98 = a98 * a120;
  a129 = a129 + a98;
  a89 = a89 * a12;
  a129 = a129 - a89;
  a89 = a113 * a129;
  a143 = a143 + a89;
  a137 = a137 - a143;
  a26 = a26 + a137;
  a143 = a27 + a37;
  a143 = a143 + a95;
  a89 = a26 / a143;
  a91 = a65 * a91;
  a98 = a39 * a73;
  a91 = a91 - a98;
  a51 = a91 * a51;
  a73 = a65 * a73;
  a45 = a39 * a45;
  a73 = a73 - a45;
  a33 = a73 * a33;
  a51 = a51 - a33;
  a145 = a119 * a145;
  a33 = a9 * a127;
  a145 = a145 - a33;
  a106 = a145 * a106;
  a127 = a119 * a127;
  a101 = a9 * a101;
  a127 = a127 - a101;
  a64 = a127 * a64;
  a106 = a106 - a64;
  a64 = a51 + a106;
  a64 = a64 / a143;
  a101 = arg[2][1];
  a14 = a14 * a16;
  a33 = cd_vif0(a19, a14);
  a33 = a101 + a33;
  a57 = a27 * a57;
  a33 = a33 + a57;
  a54 = a65 * a54;
  a50 = a39 * a50;
  a54 = a54 - a50;
  a93 = a51 * a93;
  a91 = a91 * a65;
  a73 = a73 * a39;
  a91 = a91 - a73;
  a75 = a91 * a75;
  a93 = a93 + a75;
  a54 = a54 - a93;
  a33 = a33 + a54;
  a109 = a119 * a109;
  a105 = a9 * a105;
  a109 = a109 - a105;
  a147 = a106 * a147;
  a145 = a145 * a119;
  a127 = a127 * a9;
  a145 = a145 - a127;
  a129 = a145 * a129;
  a147 = a147 + a129;
  a109 = a109 - a147;
  a33 = a33 + a109;
  a147 = a64 * a26;
  a33 = a33 - a147;
  a147 = a27 + a91;
  a147 = a147 + a145;
  a129 = a64 * a64;
  a129 = a129 * a143;
  a147 = a147 - a129;
  a129 = a33 / a147;
  a91 = a31 * a91;
  a59 = a38 * a59;
  a91 = a91 - a59;
  a145 = a42 * a145;
  a113 = a12 * a113;
  a145 = a145 - a113;
  a113 = a91 + a145;
  a51 = a31 * a51;
  a37 = a38 * a37;
  a51 = a51 - a37;
  a106 = a42 * a106;
  a95 = a12 * a95;
  a106 = a106 - a95;
  a95 = a51 + a106;
  a95 = a95 / a143;
  a37 = a95 * a64;
  a37 = a37 * a143;
  a113 = a113 - a37;
  a113 = a113 / a147;
  a37 = arg[2][2];
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a19 = cd_vif0(a19, a18);
  a11 = a11 - a19;
  a11 = a37 + a11;
  a54 = a31 * a54;
  a83 = a38 * a83;
  a54 = a54 - a83;
  a11 = a11 + a54;
  a109 = a42 * a109;
  a137 = a12 * a137;
  a109 = a109 - a137;
  a11 = a11 + a109;
  a26 = a95 * a26;
  a33 = a113 * a33;
  a26 = a26 + a33;
  a11 = a11 - a26;
  a26 = arg[3][43];
  a91 = a91 * a31;
  a51 = a51 * a38;
  a91 = a91 - a51;
  a91 = a26 + a91;
  a145 = a145 * a42;
  a106 = a106 * a12;
  a145 = a145 - a106;
  a91 = a91 + a145;
  a145 = a95 * a95;
  a145 = a145 * a143;
  a143 = a113 * a113;
  a143 = a143 * a147;
  a145 = a145 + a143;
  a91 = a91 - a145;
  a11 = a11 / a91;
  a113 = a113 * a11;
  a129 = a129 - a113;
  a64 = a64 * a129;
  a95 = a95 * a11;
  a64 = a64 + a95;
  a89 = a89 - a64;
  a64 = a4 * a89;
  a64 = a3 + a64;
  a95 = cd_splat(2.0) * a64;
  a95 = a3 + a95;
  a113 = a4 * a3;
  a113 = a0 + a113;
  a91 = a4 * a23;
  a91 = a8 + a91;
  a145 = cd_vcos(a91);
  a143 = a145 * a10;
  a91 = cd_vsin(a91);
  a147 = a91 * a13;
  a143 = a143 - a147;
  a147 = a113 + a143;
  a147 = a147 - a15;
  a147 = a7 * a147;
  a106 = a4 * a25;
  a106 = a17 + a106;
  a12 = a91 * a10;
  a42 = a145 * a13;
  a12 = a12 + a42;
  a42 = a106 + a12;
  a42 = a42 - a20;
  a42 = a16 * a42;
  a147 = a147 + a42;
  a42 = -a147;
  a42 = cd_b2d(a6 < a42);
  a147 = a21 * a147;
  a51 = a4 * a11;
  a51 = a23 + a51;
  a38 = a51 * a12;
  a38 = a64 - a38;
  a38 = a7 * a38;
  a31 = a4 * a129;
  a31 = a25 + a31;
  a33 = a51 * a143;
  a33 = a31 + a33;
  a33 = a16 * a33;
  a38 = a38 + a33;
  a38 = a22 * a38;
  a147 = a147 + a38;
  a147 = -a147;
  a147 = cd_vfmax(a6, a147);
  a38 = a147 * a7;
  a33 = cd_vif0(a42, a38);
  a33 = a5 + a33;
  a33 = a33 + a29;
  a109 = a145 * a30;
  a137 = a91 * a32;
  a109 = a109 - a137;
  a137 = a113 + a109;
  a137 = a137 - a34;
  a54 = a137 * a137;
  a83 = a91 * a30;
  a19 = a145 * a32;
  a83 = a83 + a19;
  a19 = a106 + a83;
  a19 = a19 - a40;
  a18 = a19 * a19;
  a54 = a54 + a18;
  a18 = a54 - a41;
  a18 = a18 - a43;
  a18 = a18 / a44;
  a24 = a36 * a18;
  a24 = a35 + a24;
  a14 = a24 * a137;
  a18 = a18 * a18;
  a18 = a48 - a18;
  a18 = cd_vsqrt(a18);
  a18 = a47 * a18;
  a18 = a36 * a18;
  a59 = a18 * a19;
  a14 = a14 + a59;
  a14 = a14 / a54;
  a59 = a35 * a14;
  a59 = a137 - a59;
  a24 = a24 * a19;
  a18 = a18 * a137;
  a24 = a24 - a18;
  a24 = a24 / a54;
  a54 = a35 * a24;
  a18 = a19 - a54;
  a127 = a18 * a137;
  a9 = a19 * a59;
  a127 = a127 - a9;
  a9 = a59 / a127;
  a119 = a14 * a53;
  a119 = a119 * a28;
  a119 = a119 * a55;
  a105 = a14 * a58;
  a119 = a119 - a105;
  a105 = a59 / a36;
  a93 = cd_splat(2.0) * a105;
  a93 = a93 * a61;
  a93 = a93 * a35;
  a93 = a93 * a62;
  a93 = a93 * a24;
  a75 = a51 * a83;
  a75 = a64 - a75;
  a73 = a9 * a75;
  a39 = a18 / a127;
  a65 = a51 * a109;
  a65 = a31 + a65;
  a50 = a39 * a65;
  a73 = a73 + a50;
  a93 = a93 * a73;
  a137 = a137 / a127;
  a75 = a137 * a75;
  a19 = a19 / a127;
  a65 = a19 * a65;
  a75 = a75 + a65;
  a93 = a93 * a75;
  a119 = a119 - a93;
  a93 = a105 * a61;
  a93 = a93 * a35;
  a93 = a93 * a62;
  a93 = a93 * a24;
  a65 = a75 * a75;
  a93 = a93 * a65;
  a119 = a119 + a93;
  a93 = a105 * a60;
  a127 = a93 * a28;
  a127 = a127 * a62;
  a119 = a119 + a127;
  a127 = a67 * a24;
  a119 = a119 + a127;
  a127 = a68 * a24;
  a119 = a119 + a127;
  a127 = a18 / a36;
  a50 = a69 * a127;
  a119 = a119 + a50;
  a50 = a71 * a127;
  a119 = a119 + a50;
  a50 = a72 * a24;
  a119 = a119 + a50;
  a50 = a14 * a35;
  a45 = a50 * a74;
  a119 = a119 - a45;
  a45 = a73 * a75;
  a45 = -a45;
  a45 = cd_splat(2.0) * a45;
  a98 = a62 * a127;
  a120 = a60 * a98;
  a118 = a45 * a120;
  a118 = a118 * a54;
  a119 = a119 - a118;
  a118 = a120 * a54;
  a118 = a118 * a65;
  a119 = a119 - a118;
  a118 = a105 * a62;
  a142 = a60 * a118;
  a133 = a50 * a65;
  a104 = a142 * a133;
  a119 = a119 - a104;
  a104 = a50 * a45;
  a148 = a142 * a104;
  a119 = a119 - a148;
  a98 = a61 * a98;
  a133 = a98 * a133;
  a119 = a119 - a133;
  a104 = a98 * a104;
  a119 = a119 - a104;
  a104 = a105 * a81;
  a119 = a119 - a104;
  a133 = a82 * a73;
  a119 = a119 + a133;
  a119 = a52 - a119;
  a133 = a9 * a119;
  a93 = a93 * a85;
  a148 = a127 * a86;
  a93 = a93 + a148;
  a148 = a127 * a87;
  a93 = a93 + a148;
  a73 = a73 * a73;
  a148 = a54 * a73;
  a149 = a148 * a120;
  a93 = a93 + a149;
  a118 = a61 * a118;
  a149 = a148 * a118;
  a93 = a93 - a149;
  a149 = a50 * a73;
  a150 = a142 * a149;
  a93 = a93 + a150;
  a150 = a98 * a149;
  a93 = a93 + a150;
  a93 = a93 - a104;
  a75 = a80 * a75;
  a93 = a93 - a75;
  a93 = a84 - a93;
  a75 = a137 * a93;
  a133 = a133 - a75;
  a14 = a14 * a14;
  a75 = a55 * a14;
  a104 = a56 * a75;
  a104 = a63 + a104;
  a75 = a75 * a92;
  a104 = a104 + a75;
  a24 = a24 * a24;
  a75 = a55 * a24;
  a150 = a56 * a75;
  a104 = a104 + a150;
  a75 = a92 * a75;
  a104 = a104 + a75;
  a14 = a14 * a90;
  a104 = a104 + a14;
  a24 = a24 * a90;
  a104 = a104 + a24;
  a120 = a50 * a120;
  a24 = cd_splat(2.0) * a120;
  a104 = a104 - a24;
  a50 = a50 * a118;
  a118 = cd_splat(2.0) * a50;
  a104 = a104 + a118;
  a142 = a54 * a142;
  a118 = cd_splat(2.0) * a142;
  a104 = a104 + a118;
  a54 = a54 * a98;
  a98 = cd_splat(2.0) * a54;
  a104 = a104 + a98;
  a105 = a105 * a105;
  a105 = a105 * a62;
  a98 = a78 * a105;
  a98 = a76 + a98;
  a105 = a105 * a46;
  a98 = a98 + a105;
  a127 = a127 * a127;
  a127 = a62 * a127;
  a105 = a78 * a127;
  a98 = a98 + a105;
  a127 = a46 * a127;
  a98 = a98 + a127;
  a104 = a104 + a98;
  a104 = a104 + a70;
  a127 = a9 * a104;
  a50 = a50 - a120;
  a50 = a50 + a142;
  a50 = a50 + a54;
  a50 = a50 + a98;
  a54 = a137 * a50;
  a127 = a127 - a54;
  a54 = a127 * a9;
  a142 = a9 * a50;
  a98 = a98 + a77;
  a120 = a137 * a98;
  a142 = a142 - a120;
  a120 = a142 * a137;
  a54 = a54 - a120;
  a120 = a59 * a45;
  a105 = a59 * a73;
  a120 = a120 + a105;
  a59 = a59 * a65;
  a120 = a120 + a59;
  a120 = a120 + a149;
  a149 = a51 * a51;
  a59 = a149 * a109;
  a120 = a120 - a59;
  a59 = a54 * a120;
  a127 = a127 * a39;
  a142 = a142 * a19;
  a127 = a127 - a142;
  a45 = a45 * a18;
  a45 = a45 + a148;
  a73 = a18 * a73;
  a45 = a45 + a73;
  a18 = a18 * a65;
  a45 = a45 + a18;
  a18 = a149 * a83;
  a45 = a45 - a18;
  a18 = a127 * a45;
  a59 = a59 + a18;
  a133 = a133 - a59;
  a33 = a33 + a133;
  a59 = a145 * a49;
  a18 = a91 * a66;
  a59 = a59 - a18;
  a113 = a113 + a59;
  a113 = a113 - a88;
  a18 = a113 * a113;
  a91 = a91 * a49;
  a145 = a145 * a66;
  a91 = a91 + a145;
  a106 = a106 + a91;
  a106 = a106 - a96;
  a145 = a106 * a106;
  a18 = a18 + a145;
  a145 = a18 - a97;
  a145 = a145 - a99;
  a145 = a145 / a100;
  a65 = a94 * a145;
  a65 = a79 + a65;
  a73 = a65 * a113;
  a145 = a145 * a145;
  a145 = a48 - a145;
  a145 = cd_vsqrt(a145);
  a145 = a103 * a145;
  a145 = a94 * a145;
  a148 = a145 * a106;
  a73 = a73 + a148;
  a73 = a73 / a18;
  a148 = a79 * a73;
  a148 = a113 - a148;
  a65 = a65 * a106;
  a145 = a145 * a113;
  a65 = a65 - a145;
  a65 = a65 / a18;
  a18 = a79 * a65;
  a145 = a106 - a18;
  a142 = a145 * a113;
  a105 = a106 * a148;
  a142 = a142 - a105;
  a105 = a148 / a142;
  a118 = a73 * a108;
  a118 = a118 * a28;
  a118 = a118 * a110;
  a24 = a73 * a112;
  a118 = a118 - a24;
  a24 = a148 / a94;
  a14 = cd_splat(2.0) * a24;
  a14 = a14 * a115;
  a14 = a14 * a79;
  a14 = a14 * a116;
  a14 = a14 * a65;
  a75 = a51 * a91;
  a75 = a64 - a75;
  a150 = a105 * a75;
  a151 = a145 / a142;
  a152 = a51 * a59;
  a152 = a31 + a152;
  a153 = a151 * a152;
  a150 = a150 + a153;
  a14 = a14 * a150;
  a113 = a113 / a142;
  a75 = a113 * a75;
  a106 = a106 / a142;
  a152 = a106 * a152;
  a75 = a75 + a152;
  a14 = a14 * a75;
  a118 = a118 - a14;
  a14 = a24 * a115;
  a14 = a14 * a79;
  a14 = a14 * a116;
  a14 = a14 * a65;
  a152 = a75 * a75;
  a14 = a14 * a152;
  a118 = a118 + a14;
  a14 = a24 * a114;
  a142 = a14 * a28;
  a142 = a142 * a116;
  a118 = a118 + a142;
  a142 = a121 * a65;
  a118 = a118 + a142;
  a142 = a122 * a65;
  a118 = a118 + a142;
  a142 = a145 / a94;
  a153 = a123 * a142;
  a118 = a118 + a153;
  a153 = a125 * a142;
  a118 = a118 + a153;
  a153 = a126 * a65;
  a118 = a118 + a153;
  a153 = a73 * a79;
  a154 = a153 * a128;
  a118 = a118 - a154;
  a154 = a150 * a75;
  a154 = -a154;
  a154 = cd_splat(2.0) * a154;
  a155 = a116 * a142;
  a156 = a114 * a155;
  a157 = a154 * a156;
  a157 = a157 * a18;
  a118 = a118 - a157;
  a157 = a156 * a18;
  a157 = a157 * a152;
  a118 = a118 - a157;
  a157 = a24 * a116;
  a158 = a114 * a157;
  a159 = a153 * a152;
  a160 = a158 * a159;
  a118 = a118 - a160;
  a160 = a153 * a154;
  a161 = a158 * a160;
  a118 = a118 - a161;
  a155 = a115 * a155;
  a159 = a155 * a159;
  a118 = a118 - a159;
  a160 = a155 * a160;
  a118 = a118 - a160;
  a160 = a24 * a135;
  a118 = a118 - a160;
  a159 = a136 * a150;
  a118 = a118 + a159;
  a118 = a107 - a118;
  a159 = a105 * a118;
  a14 = a14 * a139;
  a161 = a142 * a140;
  a14 = a14 + a161;
  a161 = a142 * a141;
  a14 = a14 + a161;
  a150 = a150 * a150;
  a161 = a18 * a150;
  a162 = a161 * a156;
  a14 = a14 + a162;
  a157 = a115 * a157;
  a162 = a161 * a157;
  a14 = a14 - a162;
  a162 = a153 * a150;
  a163 = a158 * a162;
  a14 = a14 + a163;
  a163 = a155 * a162;
  a14 = a14 + a163;
  a14 = a14 - a160;
  a75 = a134 * a75;
  a14 = a14 - a75;
  a14 = a138 - a14;
  a75 = a113 * a14;
  a159 = a159 - a75;
  a73 = a73 * a73;
  a75 = a110 * a73;
  a160 = a111 * a75;
  a160 = a117 + a160;
  a75 = a75 * a146;
  a160 = a160 + a75;
  a65 = a65 * a65;
  a75 = a110 * a65;
  a163 = a111 * a75;
  a160 = a160 + a163;
  a75 = a146 * a75;
  a160 = a160 + a75;
  a73 = a73 * a144;
  a160 = a160 + a73;
  a65 = a65 * a144;
  a160 = a160 + a65;
  a156 = a153 * a156;
  a65 = cd_splat(2.0) * a156;
  a160 = a160 - a65;
  a153 = a153 * a157;
  a157 = cd_splat(2.0) * a153;
  a160 = a160 + a157;
  a158 = a18 * a158;
  a157 = cd_splat(2.0) * a158;
  a160 = a160 + a157;
  a18 = a18 * a155;
  a155 = cd_splat(2.0) * a18;
  a160 = a160 + a155;
  a24 = a24 * a24;
  a24 = a24 * a116;
  a155 = a132 * a24;
  a155 = a130 + a155;
  a24 = a24 * a102;
  a155 = a155 + a24;
  a142 = a142 * a142;
  a142 = a116 * a142;
  a24 = a132 * a142;
  a155 = a155 + a24;
  a142 = a102 * a142;
  a155 = a155 + a142;
  a160 = a160 + a155;
  a160 = a160 + a124;
  a142 = a105 * a160;
  a153 = a153 - a156;
  a153 = a153 + a158;
  a153 = a153 + a18;
  a153 = a153 + a155;
  a18 = a113 * a153;
  a142 = a142 - a18;
  a18 = a142 * a105;
  a158 = a105 * a153;
  a155 = a155 + a131;
  a156 = a113 * a155;
  a158 = a158 - a156;
  a156 = a158 * a113;
  a18 = a18 - a156;
  a156 = a148 * a154;
  a24 = a148 * a150;
  a156 = a156 + a24;
  a148 = a148 * a152;
  a156 = a156 + a148;
  a156 = a156 + a162;
  a162 = a149 * a59;
  a156 = a156 - a162;
  a162 = a18 * a156;
  a142 = a142 * a151;
  a158 = a158 * a106;
  a142 = a142 - a158;
  a154 = a154 * a145;
  a154 = a154 + a161;
  a150 = a145 * a150;
  a154 = a154 + a150;
  a145 = a145 * a152;
  a154 = a154 + a145;
  a149 = a149 * a91;
  a154 = a154 - a149;
  a149 = a142 * a154;
  a162 = a162 + a149;
  a159 = a159 - a162;
  a33 = a33 + a159;
  a162 = a27 + a54;
  a162 = a162 + a18;
  a149 = a33 / a162;
  a104 = a39 * a104;
  a145 = a19 * a50;
  a104 = a104 - a145;
  a9 = a104 * a9;
  a50 = a39 * a50;
  a98 = a19 * a98;
  a50 = a50 - a98;
  a137 = a50 * a137;
  a9 = a9 - a137;
  a160 = a151 * a160;
  a137 = a106 * a153;
  a160 = a160 - a137;
  a105 = a160 * a105;
  a153 = a151 * a153;
  a155 = a106 * a155;
  a153 = a153 - a155;
  a113 = a153 * a113;
  a105 = a105 - a113;
  a113 = a9 + a105;
  a113 = a113 / a162;
  a147 = a147 * a16;
  a155 = cd_vif0(a42, a147);
  a155 = a101 + a155;
  a155 = a155 + a57;
  a119 = a39 * a119;
  a93 = a19 * a93;
  a119 = a119 - a93;
  a120 = a9 * a120;
  a104 = a104 * a39;
  a50 = a50 * a19;
  a104 = a104 - a50;
  a45 = a104 * a45;
  a120 = a120 + a45;
  a119 = a119 - a120;
  a155 = a155 + a119;
  a118 = a151 * a118;
  a14 = a106 * a14;
  a118 = a118 - a14;
  a156 = a105 * a156;
  a160 = a160 * a151;
  a153 = a153 * a106;
  a160 = a160 - a153;
  a154 = a160 * a154;
  a156 = a156 + a154;
  a118 = a118 - a156;
  a155 = a155 + a118;
  a156 = a113 * a33;
  a155 = a155 - a156;
  a156 = a27 + a104;
  a156 = a156 + a160;
  a154 = a113 * a113;
  a154 = a154 * a162;
  a156 = a156 - a154;
  a154 = a155 / a156;
  a104 = a109 * a104;
  a127 = a83 * a127;
  a104 = a104 - a127;
  a160 = a59 * a160;
  a142 = a91 * a142;
  a160 = a160 - a142;
  a142 = a104 + a160;
  a9 = a109 * a9;
  a54 = a83 * a54;
  a9 = a9 - a54;
  a105 = a59 * a105;
  a18 = a91 * a18;
  a105 = a105 - a18;
  a18 = a9 + a105;
  a18 = a18 / a162;
  a54 = a18 * a113;
  a54 = a54 * a162;
  a142 = a142 - a54;
  a142 = a142 / a156;
  a143 = a143 * a147;
  a143 = cd_vif0(a42, a143);
  a12 = a12 * a38;
  a42 = cd_vif0(a42, a12);
  a143 = a143 - a42;
  a143 = a37 + a143;
  a119 = a109 * a119;
  a133 = a83 * a133;
  a119 = a119 - a133;
  a143 = a143 + a119;
  a118 = a59 * a118;
  a159 = a91 * a159;
  a118 = a118 - a159;
  a143 = a143 + a118;
  a33 = a18 * a33;
  a155 = a142 * a155;
  a33 = a33 + a155;
  a143 = a143 - a33;
  a104 = a104 * a109;
  a9 = a9 * a83;
  a104 = a104 - a9;
  a104 = a26 + a104;
  a160 = a160 * a59;
  a105 = a105 * a91;
  a160 = a160 - a105;
  a104 = a104 + a160;
  a160 = a18 * a18;
  a160 = a160 * a162;
  a162 = a142 * a142;
  a162 = a162 * a156;
  a160 = a160 + a162;
  a104 = a104 - a160;
  a143 = a143 / a104;
  a142 = a142 * a143;
  a154 = a154 - a142;
  a113 = a113 * a154;
  a18 = a18 * a143;
  a113 = a113 + a18;
  a149 = a149 - a113;
  a113 = a4 * a149;
  a113 = a3 + a113;
  a18 = cd_splat(2.0) * a113;
  a95 = a95 + a18;
  a64 = a4 * a64;
  a64 = a0 + a64;
  a18 = a4 * a51;
  a18 = a8 + a18;
  a142 = cd_vcos(a18);
  a104 = a142 * a10;
  a18 = cd_vsin(a18);
  a160 = a18 * a13;
  a104 = a104 - a160;
  a160 = a64 + a104;
  a160 = a160 - a15;
  a160 = a7 * a160;
  a162 = a4 * a31;
  a162 = a17 + a162;
  a156 = a18 * a10;
  a105 = a142 * a13;
  a156 = a156 + a105;
  a105 = a162 + a156;
  a105 = a105 - a20;
  a105 = a16 * a105;
  a160 = a160 + a105;
  a105 = -a160;
  a105 = cd_b2d(a6 < a105);
  a160 = a21 * a160;
  a91 = a4 * a143;
  a91 = a23 + a91;
  a59 = a91 * a156;
  a59 = a113 - a59;
  a59 = a7 * a59;
  a4 = a4 * a154;
  a4 = a25 + a4;
  a9 = a91 * a104;
  a9 = a4 + a9;
  a9 = a16 * a9;
  a59 = a59 + a9;
  a59 = a22 * a59;
  a160 = a160 + a59;
  a160 = -a160;
  a160 = cd_vfmax(a6, a160);
  a59 = a160 * a7;
  a9 = cd_vif0(a105, a59);
  a9 = a5 + a9;
  a9 = a9 + a29;
  a83 = a142 * a30;
  a109 = a18 * a32;
  a83 = a83 - a109;
  a109 = a64 + a83;
  a109 = a109 - a34;
  a33 = a109 * a109;
  a155 = a18 * a30;
  a118 = a142 * a32;
  a155 = a155 + a118;
  a118 = a162 + a155;
  a118 = a118 - a40;
  a159 = a118 * a118;
  a33 = a33 + a159;
  a159 = a33 - a41;
  a159 = a159 - a43;
  a159 = a159 / a44;
  a119 = a36 * a159;
  a119 = a35 + a119;
  a133 = a119 * a109;
  a159 = a159 * a159;
  a159 = a48 - a159;
  a159 = cd_vsqrt(a159);
  a159 = a47 * a159;
  a159 = a36 * a159;
  a42 = a159 * a118;
  a133 = a133 + a42;
  a133 = a133 / a33;
  a42 = a35 * a133;
  a42 = a109 - a42;
  a119 = a119 * a118;
  a159 = a159 * a109;
  a119 = a119 - a159;
  a119 = a119 / a33;
  a33 = a35 * a119;
  a159 = a118 - a33;
  a12 = a159 * a109;
  a38 = a118 * a42;
  a12 = a12 - a38;
  a38 = a42 / a12;
  a147 = a133 * a53;
  a147 = a147 * a28;
  a147 = a147 * a55;
  a54 = a133 * a58;
  a147 = a147 - a54;
  a54 = a42 / a36;
  a127 = cd_splat(2.0) * a54;
  a127 = a127 * a61;
  a127 = a127 * a35;
  a127 = a127 * a62;
  a127 = a127 * a119;
  a153 = a91 * a155;
  a153 = a113 - a153;
  a106 = a38 * a153;
  a151 = a159 / a12;
  a14 = a91 * a83;
  a14 = a4 + a14;
  a120 = a151 * a14;
  a106 = a106 + a120;
  a127 = a127 * a106;
  a109 = a109 / a12;
  a153 = a109 * a153;
  a118 = a118 / a12;
  a14 = a118 * a14;
  a153 = a153 + a14;
  a127 = a127 * a153;
  a147 = a147 - a127;
  a127 = a54 * a61;
  a127 = a127 * a35;
  a127 = a127 * a62;
  a127 = a127 * a119;
  a14 = a153 * a153;
  a127 = a127 * a14;
  a147 = a147 + a127;
  a127 = a54 * a60;
  a12 = a127 * a28;
  a12 = a12 * a62;
  a147 = a147 + a12;
  a12 = a67 * a119;
  a147 = a147 + a12;
  a12 = a68 * a119;
  a147 = a147 + a12;
  a12 = a159 / a36;
  a120 = a69 * a12;
  a147 = a147 + a120;
  a120 = a71 * a12;
  a147 = a147 + a120;
  a120 = a72 * a119;
  a147 = a147 + a120;
  a120 = a133 * a35;
  a45 = a120 * a74;
  a147 = a147 - a45;
  a45 = a106 * a153;
  a45 = -a45;
  a45 = cd_splat(2.0) * a45;
  a50 = a62 * a12;
  a19 = a60 * a50;
  a39 = a45 * a19;
  a39 = a39 * a33;
  a147 = a147 - a39;
  a39 = a19 * a33;
  a39 = a39 * a14;
  a147 = a147 - a39;
  a39 = a54 * a62;
  a93 = a60 * a39;
  a137 = a120 * a14;
  a98 = a93 * a137;
  a147 = a147 - a98;
  a98 = a120 * a45;
  a145 = a93 * a98;
  a147 = a147 - a145;
  a50 = a61 * a50;
  a137 = a50 * a137;
  a147 = a147 - a137;
  a98 = a50 * a98;
  a147 = a147 - a98;
  a98 = a54 * a81;
  a147 = a147 - a98;
  a137 = a82 * a106;
  a147 = a147 + a137;
  a147 = a52 - a147;
  a137 = a38 * a147;
  a127 = a127 * a85;
  a145 = a12 * a86;
  a127 = a127 + a145;
  a145 = a12 * a87;
  a127 = a127 + a145;
  a106 = a106 * a106;
  a145 = a33 * a106;
  a152 = a145 * a19;
  a127 = a127 + a152;
  a39 = a61 * a39;
  a152 = a145 * a39;
  a127 = a127 - a152;
  a152 = a120 * a106;
  a150 = a93 * a152;
  a127 = a127 + a150;
  a150 = a50 * a152;
  a127 = a127 + a150;
  a127 = a127 - a98;
  a153 = a80 * a153;
  a127 = a127 - a153;
  a127 = a84 - a127;
  a153 = a109 * a127;
  a137 = a137 - a153;
  a133 = a133 * a133;
  a153 = a55 * a133;
  a98 = a56 * a153;
  a98 = a63 + a98;
  a153 = a153 * a92;
  a98 = a98 + a153;
  a119 = a119 * a119;
  a153 = a55 * a119;
  a150 = a56 * a153;
  a98 = a98 + a150;
  a153 = a92 * a153;
  a98 = a98 + a153;
  a133 = a133 * a90;
  a98 = a98 + a133;
  a119 = a119 * a90;
  a98 = a98 + a119;
  a19 = a120 * a19;
  a119 = cd_splat(2.0) * a19;
  a98 = a98 - a119;
  a120 = a120 * a39;
  a39 = cd_splat(2.0) * a120;
  a98 = a98 + a39;
  a93 = a33 * a93;
  a39 = cd_splat(2.0) * a93;
  a98 = a98 + a39;
  a33 = a33 * a50;
  a50 = cd_splat(2.0) * a33;
  a98 = a98 + a50;
  a54 = a54 * a54;
  a54 = a54 * a62;
  a50 = a78 * a54;
  a50 = a76 + a50;
  a54 = a54 * a46;
  a50 = a50 + a54;
  a12 = a12 * a12;
  a12 = a62 * a12;
  a54 = a78 * a12;
  a50 = a50 + a54;
  a12 = a46 * a12;
  a50 = a50 + a12;
  a98 = a98 + a50;
  a98 = a98 + a70;
  a12 = a38 * a98;
  a120 = a120 - a19;
  a120 = a120 + a93;
  a120 = a120 + a33;
  a120 = a120 + a50;
  a33 = a109 * a120;
  a12 = a12 - a33;
  a33 = a12 * a38;
  a93 = a38 * a120;
  a50 = a50 + a77;
  a19 = a109 * a50;
  a93 = a93 - a19;
  a19 = a93 * a109;
  a33 = a33 - a19;
  a19 = a42 * a45;
  a54 = a42 * a106;
  a19 = a19 + a54;
  a42 = a42 * a14;
  a19 = a19 + a42;
  a19 = a19 + a152;
  a152 = a91 * a91;
  a42 = a152 * a83;
  a19 = a19 - a42;
  a42 = a33 * a19;
  a12 = a12 * a151;
  a93 = a93 * a118;
  a12 = a12 - a93;
  a45 = a45 * a159;
  a45 = a45 + a145;
  a106 = a159 * a106;
  a45 = a45 + a106;
  a159 = a159 * a14;
  a45 = a45 + a159;
  a159 = a152 * a155;
  a45 = a45 - a159;
  a159 = a12 * a45;
  a42 = a42 + a159;
  a137 = a137 - a42;
  a9 = a9 + a137;
  a42 = a142 * a49;
  a159 = a18 * a66;
  a42 = a42 - a159;
  a64 = a64 + a42;
  a64 = a64 - a88;
  a159 = a64 * a64;
  a18 = a18 * a49;
  a142 = a142 * a66;
  a18 = a18 + a142;
  a162 = a162 + a18;
  a162 = a162 - a96;
  a142 = a162 * a162;
  a159 = a159 + a142;
  a142 = a159 - a97;
  a142 = a142 - a99;
  a142 = a142 / a100;
  a14 = a94 * a142;
  a14 = a79 + a14;
  a106 = a14 * a64;
  a142 = a142 * a142;
  a142 = a48 - a142;
  a142 = cd_vsqrt(a142);
  a142 = a103 * a142;
  a142 = a94 * a142;
  a145 = a142 * a162;
  a106 = a106 + a145;
  a106 = a106 / a159;
  a145 = a79 * a106;
  a145 = a64 - a145;
  a14 = a14 * a162;
  a142 = a142 * a64;
  a14 = a14 - a142;
  a14 = a14 / a159;
  a159 = a79 * a14;
  a142 = a162 - a159;
  a93 = a142 * a64;
  a54 = a162 * a145;
  a93 = a93 - a54;
  a54 = a145 / a93;
  a39 = a106 * a108;
  a39 = a39 * a28;
  a39 = a39 * a110;
  a119 = a106 * a112;
  a39 = a39 - a119;
  a119 = a145 / a94;
  a133 = cd_splat(2.0) * a119;
  a133 = a133 * a115;
  a133 = a133 * a79;
  a133 = a133 * a116;
  a133 = a133 * a14;
  a153 = a91 * a18;
  a153 = a113 - a153;
  a150 = a54 * a153;
  a161 = a142 / a93;
  a158 = a91 * a42;
  a158 = a4 + a158;
  a148 = a161 * a158;
  a150 = a150 + a148;
  a133 = a133 * a150;
  a64 = a64 / a93;
  a153 = a64 * a153;
  a162 = a162 / a93;
  a158 = a162 * a158;
  a153 = a153 + a158;
  a133 = a133 * a153;
  a39 = a39 - a133;
  a133 = a119 * a115;
  a133 = a133 * a79;
  a133 = a133 * a116;
  a133 = a133 * a14;
  a158 = a153 * a153;
  a133 = a133 * a158;
  a39 = a39 + a133;
  a133 = a119 * a114;
  a93 = a133 * a28;
  a93 = a93 * a116;
  a39 = a39 + a93;
  a93 = a121 * a14;
  a39 = a39 + a93;
  a93 = a122 * a14;
  a39 = a39 + a93;
  a93 = a142 / a94;
  a148 = a123 * a93;
  a39 = a39 + a148;
  a148 = a125 * a93;
  a39 = a39 + a148;
  a148 = a126 * a14;
  a39 = a39 + a148;
  a148 = a106 * a79;
  a24 = a148 * a128;
  a39 = a39 - a24;
  a24 = a150 * a153;
  a24 = -a24;
  a24 = cd_splat(2.0) * a24;
  a157 = a116 * a93;
  a65 = a114 * a157;
  a73 = a24 * a65;
  a73 = a73 * a159;
  a39 = a39 - a73;
  a73 = a65 * a159;
  a73 = a73 * a158;
  a39 = a39 - a73;
  a73 = a119 * a116;
  a75 = a114 * a73;
  a163 = a148 * a158;
  a164 = a75 * a163;
  a39 = a39 - a164;
  a164 = a148 * a24;
  a165 = a75 * a164;
  a39 = a39 - a165;
  a157 = a115 * a157;
  a163 = a157 * a163;
  a39 = a39 - a163;
  a164 = a157 * a164;
  a39 = a39 - a164;
  a164 = a119 * a135;
  a39 = a39 - a164;
  a163 = a136 * a150;
  a39 = a39 + a163;
  a39 = a107 - a39;
  a163 = a54 * a39;
  a133 = a133 * a139;
  a165 = a93 * a140;
  a133 = a133 + a165;
  a165 = a93 * a141;
  a133 = a133 + a165;
  a150 = a150 * a150;
  a165 = a159 * a150;
  a166 = a165 * a65;
  a133 = a133 + a166;
  a73 = a115 * a73;
  a166 = a165 * a73;
  a133 = a133 - a166;
  a166 = a148 * a150;
  a167 = a75 * a166;
  a133 = a133 + a167;
  a167 = a157 * a166;
  a133 = a133 + a167;
  a133 = a133 - a164;
  a153 = a134 * a153;
  a133 = a133 - a153;
  a133 = a138 - a133;
  a153 = a64 * a133;
  a163 = a163 - a153;
  a106 = a106 * a106;
  a153 = a110 * a106;
  a164 = a111 * a153;
  a164 = a117 + a164;
  a153 = a153 * a146;
  a164 = a164 + a153;
  a14 = a14 * a14;
  a153 = a110 * a14;
  a167 = a111 * a153;
  a164 = a164 + a167;
  a153 = a146 * a153;
  a164 = a164 + a153;
  a106 = a106 * a144;
  a164 = a164 + a106;
  a14 = a14 * a144;
  a164 = a164 + a14;
  a65 = a148 * a65;
  a14 = cd_splat(2.0) * a65;
  a164 = a164 - a14;
  a148 = a148 * a73;
  a73 = cd_splat(2.0) * a148;
  a164 = a164 + a73;
  a75 = a159 * a75;
  a73 = cd_splat(2.0) * a75;
  a164 = a164 + a73;
  a159 = a159 * a157;
  a157 = cd_splat(2.0) * a159;
  a164 = a164 + a157;
  a119 = a119 * a119;
  a119 = a119 * a116;
  a157 = a132 * a119;
  a157 = a130 + a157;
  a119 = a119 * a102;
  a157 = a157 + a119;
  a93 = a93 * a93;
  a93 = a116 * a93;
  a119 = a132 * a93;
  a157 = a157 + a119;
  a93 = a102 * a93;
  a157 = a157 + a93;
  a164 = a164 + a157;
  a164 = a164 + a124;
  a93 = a54 * a164;
  a148 = a148 - a65;
  a148 = a148 + a75;
  a148 = a148 + a159;
  a148 = a148 + a157;
  a159 = a64 * a148;
  a93 = a93 - a159;
  a159 = a93 * a54;
  a75 = a54 * a148;
  a157 = a157 + a131;
  a65 = a64 * a157;
  a75 = a75 - a65;
  a65 = a75 * a64;
  a159 = a159 - a65;
  a65 = a145 * a24;
  a119 = a145 * a150;
  a65 = a65 + a119;
  a145 = a145 * a158;
  a65 = a65 + a145;
  a65 = a65 + a166;
  a166 = a152 * a42;
  a65 = a65 - a166;
  a166 = a159 * a65;
  a93 = a93 * a161;
  a75 = a75 * a162;
  a93 = a93 - a75;
  a24 = a24 * a142;
  a24 = a24 + a165;
  a150 = a142 * a150;
  a24 = a24 + a150;
  a142 = a142 * a158;
  a24 = a24 + a142;
  a152 = a152 * a18;
  a24 = a24 - a152;
  a152 = a93 * a24;
  a166 = a166 + a152;
  a163 = a163 - a166;
  a9 = a9 + a163;
  a166 = a27 + a33;
  a166 = a166 + a159;
  a152 = a9 / a166;
  a98 = a151 * a98;
  a142 = a118 * a120;
  a98 = a98 - a142;
  a38 = a98 * a38;
  a120 = a151 * a120;
  a50 = a118 * a50;
  a120 = a120 - a50;
  a109 = a120 * a109;
  a38 = a38 - a109;
  a164 = a161 * a164;
  a109 = a162 * a148;
  a164 = a164 - a109;
  a54 = a164 * a54;
  a148 = a161 * a148;
  a157 = a162 * a157;
  a148 = a148 - a157;
  a64 = a148 * a64;
  a54 = a54 - a64;
  a64 = a38 + a54;
  a64 = a64 / a166;
  a160 = a160 * a16;
  a157 = cd_vif0(a105, a160);
  a157 = a101 + a157;
  a157 = a157 + a57;
  a147 = a151 * a147;
  a127 = a118 * a127;
  a147 = a147 - a127;
  a19 = a38 * a19;
  a98 = a98 * a151;
  a120 = a120 * a118;
  a98 = a98 - a120;
  a45 = a98 * a45;
  a19 = a19 + a45;
  a147 = a147 - a19;
  a157 = a157 + a147;
  a39 = a161 * a39;
  a133 = a162 * a133;
  a39 = a39 - a133;
  a65 = a54 * a65;
  a164 = a164 * a161;
  a148 = a148 * a162;
  a164 = a164 - a148;
  a24 = a164 * a24;
  a65 = a65 + a24;
  a39 = a39 - a65;
  a157 = a157 + a39;
  a65 = a64 * a9;
  a157 = a157 - a65;
  a65 = a27 + a98;
  a65 = a65 + a164;
  a24 = a64 * a64;
  a24 = a24 * a166;
  a65 = a65 - a24;
  a24 = a157 / a65;
  a98 = a83 * a98;
  a12 = a155 * a12;
  a98 = a98 - a12;
  a164 = a42 * a164;
  a93 = a18 * a93;
  a164 = a164 - a93;
  a93 = a98 + a164;
  a38 = a83 * a38;
  a33 = a155 * a33;
  a38 = a38 - a33;
  a54 = a42 * a54;
  a159 = a18 * a159;
  a54 = a54 - a159;
  a159 = a38 + a54;
  a159 = a159 / a166;
  a33 = a159 * a64;
  a33 = a33 * a166;
  a93 = a93 - a33;
  a93 = a93 / a65;
  a104 = a104 * a160;
  a104 = cd_vif0(a105, a104);
  a156 = a156 * a59;
  a105 = cd_vif0(a105, a156);
  a104 = a104 - a105;
  a104 = a37 + a104;
  a147 = a83 * a147;
  a137 = a155 * a137;
  a147 = a147 - a137;
  a104 = a104 + a147;
  a39 = a42 * a39;
  a163 = a18 * a163;
  a39 = a39 - a163;
  a104 = a104 + a39;
  a9 = a159 * a9;
  a157 = a93 * a157;
  a9 = a9 + a157;
  a104 = a104 - a9;
  a98 = a98 * a83;
  a38 = a38 * a155;
  a98 = a98 - a38;
  a98 = a26 + a98;
  a164 = a164 * a42;
  a54 = a54 * a18;
  a164 = a164 - a54;
  a98 = a98 + a164;
  a164 = a159 * a159;
  a164 = a164 * a166;
  a166 = a93 * a93;
  a166 = a166 * a65;
  a164 = a164 + a166;
  a98 = a98 - a164;
  a104 = a104 / a98;
  a93 = a93 * a104;
  a24 = a24 - a93;
  a64 = a64 * a24;
  a159 = a159 * a104;
  a64 = a64 + a159;
  a152 = a152 - a64;
  a64 = a1 * a152;
  a64 = a3 + a64;
  a95 = a95 + a64;
  a95 = a2 * a95;
  a95 = a0 + a95;
  res[0][0] = a95;
  a31 = cd_splat(2.0) * a31;
  a31 = a25 + a31;
  a95 = cd_splat(2.0) * a4;
  a31 = a31 + a95;
  a95 = a1 * a24;
  a95 = a25 + a95;
  a31 = a31 + a95;
  a31 = a2 * a31;
  a31 = a17 + a31;
  res[0][1] = a31;
  a51 = cd_splat(2.0) * a51;
  a51 = a23 + a51;
  a31 = cd_splat(2.0) * a91;
  a51 = a51 + a31;
  a31 = a1 * a104;
  a31 = a23 + a31;
  a51 = a51 + a31;
  a51 = a2 * a51;
  a51 = a8 + a51;
  res[0][2] = a51;
  a149 = cd_splat(2.0) * a149;
  a89 = a89 + a149;
  a152 = cd_splat(2.0) * a152;
  a89 = a89 + a152;
  a113 = a1 * a113;
  a0 = a0 + a113;
  a91 = a1 * a91;
  a8 = a8 + a91;
  a91 = cd_vcos(a8);
  a113 = a91 * a10;
  a8 = cd_vsin(a8);
  a152 = a8 * a13;
  a113 = a113 - a152;
  a152 = a0 + a113;
  a152 = a152 - a15;
  a152 = a7 * a152;
  a1 = a1 * a4;
  a17 = a17 + a1;
  a10 = a8 * a10;
  a13 = a91 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a152 = a152 + a13;
  a13 = -a152;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a152;
  a152 = a31 * a10;
  a152 = a64 - a152;
  a152 = a7 * a152;
  a20 = a31 * a113;
  a20 = a95 + a20;
  a20 = a16 * a20;
  a152 = a152 + a20;
  a22 = a22 * a152;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a29 = a91 * a30;
  a21 = a8 * a32;
  a29 = a29 - a21;
  a21 = a0 + a29;
  a21 = a21 - a34;
  a34 = a21 * a21;
  a30 = a8 * a30;
  a32 = a91 * a32;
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
  a152 = cd_splat(2.0) * a58;
  a152 = a152 * a61;
  a152 = a152 * a35;
  a152 = a152 * a62;
  a152 = a152 * a44;
  a20 = a31 * a30;
  a20 = a64 - a20;
  a1 = a22 * a20;
  a4 = a47 / a40;
  a15 = a31 * a29;
  a15 = a95 + a15;
  a149 = a4 * a15;
  a1 = a1 + a149;
  a152 = a152 * a1;
  a21 = a21 / a40;
  a20 = a21 * a20;
  a32 = a32 / a40;
  a15 = a32 * a15;
  a20 = a20 + a15;
  a152 = a152 * a20;
  a53 = a53 - a152;
  a152 = a58 * a61;
  a152 = a152 * a35;
  a152 = a152 * a62;
  a152 = a152 * a44;
  a15 = a20 * a20;
  a152 = a152 * a15;
  a53 = a53 + a152;
  a152 = a58 * a60;
  a40 = a152 * a28;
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
  a74 = a1 * a20;
  a74 = -a74;
  a74 = cd_splat(2.0) * a74;
  a72 = a62 * a36;
  a71 = a60 * a72;
  a69 = a74 * a71;
  a69 = a69 * a34;
  a53 = a53 - a69;
  a69 = a71 * a34;
  a69 = a69 * a15;
  a53 = a53 - a69;
  a69 = a58 * a62;
  a60 = a60 * a69;
  a68 = a35 * a15;
  a67 = a60 * a68;
  a53 = a53 - a67;
  a67 = a35 * a74;
  a40 = a60 * a67;
  a53 = a53 - a40;
  a72 = a61 * a72;
  a68 = a72 * a68;
  a53 = a53 - a68;
  a67 = a72 * a67;
  a53 = a53 - a67;
  a81 = a58 * a81;
  a53 = a53 - a81;
  a82 = a82 * a1;
  a53 = a53 + a82;
  a52 = a52 - a53;
  a53 = a22 * a52;
  a152 = a152 * a85;
  a86 = a36 * a86;
  a152 = a152 + a86;
  a87 = a36 * a87;
  a152 = a152 + a87;
  a1 = a1 * a1;
  a87 = a34 * a1;
  a86 = a87 * a71;
  a152 = a152 + a86;
  a61 = a61 * a69;
  a69 = a87 * a61;
  a152 = a152 - a69;
  a69 = a35 * a1;
  a86 = a60 * a69;
  a152 = a152 + a86;
  a86 = a72 * a69;
  a152 = a152 + a86;
  a152 = a152 - a81;
  a80 = a80 * a20;
  a152 = a152 - a80;
  a84 = a84 - a152;
  a152 = a21 * a84;
  a53 = a53 - a152;
  a43 = a43 * a43;
  a152 = a55 * a43;
  a80 = a56 * a152;
  a63 = a63 + a80;
  a152 = a152 * a92;
  a63 = a63 + a152;
  a44 = a44 * a44;
  a55 = a55 * a44;
  a56 = a56 * a55;
  a63 = a63 + a56;
  a92 = a92 * a55;
  a63 = a63 + a92;
  a43 = a43 * a90;
  a63 = a63 + a43;
  a44 = a44 * a90;
  a63 = a63 + a44;
  a71 = a35 * a71;
  a44 = cd_splat(2.0) * a71;
  a63 = a63 - a44;
  a35 = a35 * a61;
  a61 = cd_splat(2.0) * a35;
  a63 = a63 + a61;
  a60 = a34 * a60;
  a61 = cd_splat(2.0) * a60;
  a63 = a63 + a61;
  a34 = a34 * a72;
  a72 = cd_splat(2.0) * a34;
  a63 = a63 + a72;
  a58 = a58 * a58;
  a58 = a58 * a62;
  a72 = a78 * a58;
  a76 = a76 + a72;
  a58 = a58 * a46;
  a76 = a76 + a58;
  a36 = a36 * a36;
  a62 = a62 * a36;
  a78 = a78 * a62;
  a76 = a76 + a78;
  a46 = a46 * a62;
  a76 = a76 + a46;
  a63 = a63 + a76;
  a63 = a63 + a70;
  a70 = a22 * a63;
  a35 = a35 - a71;
  a35 = a35 + a60;
  a35 = a35 + a34;
  a35 = a35 + a76;
  a34 = a21 * a35;
  a70 = a70 - a34;
  a34 = a70 * a22;
  a60 = a22 * a35;
  a76 = a76 + a77;
  a77 = a21 * a76;
  a60 = a60 - a77;
  a77 = a60 * a21;
  a34 = a34 - a77;
  a77 = a41 * a74;
  a71 = a41 * a1;
  a77 = a77 + a71;
  a41 = a41 * a15;
  a77 = a77 + a41;
  a77 = a77 + a69;
  a69 = a31 * a31;
  a41 = a69 * a29;
  a77 = a77 - a41;
  a41 = a34 * a77;
  a70 = a70 * a4;
  a60 = a60 * a32;
  a70 = a70 - a60;
  a74 = a74 * a47;
  a74 = a74 + a87;
  a1 = a47 * a1;
  a74 = a74 + a1;
  a47 = a47 * a15;
  a74 = a74 + a47;
  a47 = a69 * a30;
  a74 = a74 - a47;
  a47 = a70 * a74;
  a41 = a41 + a47;
  a53 = a53 - a41;
  a5 = a5 + a53;
  a41 = a91 * a49;
  a47 = a8 * a66;
  a41 = a41 - a47;
  a0 = a0 + a41;
  a0 = a0 - a88;
  a88 = a0 * a0;
  a8 = a8 * a49;
  a91 = a91 * a66;
  a8 = a8 + a91;
  a17 = a17 + a8;
  a17 = a17 - a96;
  a96 = a17 * a17;
  a88 = a88 + a96;
  a97 = a88 - a97;
  a97 = a97 - a99;
  a97 = a97 / a100;
  a100 = a94 * a97;
  a100 = a79 + a100;
  a99 = a100 * a0;
  a97 = a97 * a97;
  a48 = a48 - a97;
  a48 = cd_vsqrt(a48);
  a103 = a103 * a48;
  a103 = a94 * a103;
  a48 = a103 * a17;
  a99 = a99 + a48;
  a99 = a99 / a88;
  a48 = a79 * a99;
  a48 = a0 - a48;
  a100 = a100 * a17;
  a103 = a103 * a0;
  a100 = a100 - a103;
  a100 = a100 / a88;
  a88 = a79 * a100;
  a103 = a17 - a88;
  a97 = a103 * a0;
  a96 = a17 * a48;
  a97 = a97 - a96;
  a96 = a48 / a97;
  a108 = a99 * a108;
  a108 = a108 * a28;
  a108 = a108 * a110;
  a112 = a99 * a112;
  a108 = a108 - a112;
  a112 = a48 / a94;
  a91 = cd_splat(2.0) * a112;
  a91 = a91 * a115;
  a91 = a91 * a79;
  a91 = a91 * a116;
  a91 = a91 * a100;
  a66 = a31 * a8;
  a64 = a64 - a66;
  a66 = a96 * a64;
  a49 = a103 / a97;
  a31 = a31 * a41;
  a95 = a95 + a31;
  a31 = a49 * a95;
  a66 = a66 + a31;
  a91 = a91 * a66;
  a0 = a0 / a97;
  a64 = a0 * a64;
  a17 = a17 / a97;
  a95 = a17 * a95;
  a64 = a64 + a95;
  a91 = a91 * a64;
  a108 = a108 - a91;
  a91 = a112 * a115;
  a91 = a91 * a79;
  a91 = a91 * a116;
  a91 = a91 * a100;
  a95 = a64 * a64;
  a91 = a91 * a95;
  a108 = a108 + a91;
  a91 = a112 * a114;
  a28 = a91 * a28;
  a28 = a28 * a116;
  a108 = a108 + a28;
  a121 = a121 * a100;
  a108 = a108 + a121;
  a122 = a122 * a100;
  a108 = a108 + a122;
  a94 = a103 / a94;
  a123 = a123 * a94;
  a108 = a108 + a123;
  a125 = a125 * a94;
  a108 = a108 + a125;
  a126 = a126 * a100;
  a108 = a108 + a126;
  a79 = a99 * a79;
  a128 = a79 * a128;
  a108 = a108 - a128;
  a128 = a66 * a64;
  a128 = -a128;
  a128 = cd_splat(2.0) * a128;
  a126 = a116 * a94;
  a125 = a114 * a126;
  a123 = a128 * a125;
  a123 = a123 * a88;
  a108 = a108 - a123;
  a123 = a125 * a88;
  a123 = a123 * a95;
  a108 = a108 - a123;
  a123 = a112 * a116;
  a114 = a114 * a123;
  a122 = a79 * a95;
  a121 = a114 * a122;
  a108 = a108 - a121;
  a121 = a79 * a128;
  a28 = a114 * a121;
  a108 = a108 - a28;
  a126 = a115 * a126;
  a122 = a126 * a122;
  a108 = a108 - a122;
  a121 = a126 * a121;
  a108 = a108 - a121;
  a135 = a112 * a135;
  a108 = a108 - a135;
  a136 = a136 * a66;
  a108 = a108 + a136;
  a107 = a107 - a108;
  a108 = a96 * a107;
  a91 = a91 * a139;
  a140 = a94 * a140;
  a91 = a91 + a140;
  a141 = a94 * a141;
  a91 = a91 + a141;
  a66 = a66 * a66;
  a141 = a88 * a66;
  a140 = a141 * a125;
  a91 = a91 + a140;
  a115 = a115 * a123;
  a123 = a141 * a115;
  a91 = a91 - a123;
  a123 = a79 * a66;
  a140 = a114 * a123;
  a91 = a91 + a140;
  a140 = a126 * a123;
  a91 = a91 + a140;
  a91 = a91 - a135;
  a134 = a134 * a64;
  a91 = a91 - a134;
  a138 = a138 - a91;
  a91 = a0 * a138;
  a108 = a108 - a91;
  a99 = a99 * a99;
  a91 = a110 * a99;
  a134 = a111 * a91;
  a117 = a117 + a134;
  a91 = a91 * a146;
  a117 = a117 + a91;
  a100 = a100 * a100;
  a110 = a110 * a100;
  a111 = a111 * a110;
  a117 = a117 + a111;
  a146 = a146 * a110;
  a117 = a117 + a146;
  a99 = a99 * a144;
  a117 = a117 + a99;
  a100 = a100 * a144;
  a117 = a117 + a100;
  a125 = a79 * a125;
  a100 = cd_splat(2.0) * a125;
  a117 = a117 - a100;
  a79 = a79 * a115;
  a115 = cd_splat(2.0) * a79;
  a117 = a117 + a115;
  a114 = a88 * a114;
  a115 = cd_splat(2.0) * a114;
  a117 = a117 + a115;
  a88 = a88 * a126;
  a126 = cd_splat(2.0) * a88;
  a117 = a117 + a126;
  a112 = a112 * a112;
  a112 = a112 * a116;
  a126 = a132 * a112;
  a130 = a130 + a126;
  a112 = a112 * a102;
  a130 = a130 + a112;
  a94 = a94 * a94;
  a116 = a116 * a94;
  a132 = a132 * a116;
  a130 = a130 + a132;
  a102 = a102 * a116;
  a130 = a130 + a102;
  a117 = a117 + a130;
  a117 = a117 + a124;
  a124 = a96 * a117;
  a79 = a79 - a125;
  a79 = a79 + a114;
  a79 = a79 + a88;
  a79 = a79 + a130;
  a88 = a0 * a79;
  a124 = a124 - a88;
  a88 = a124 * a96;
  a114 = a96 * a79;
  a130 = a130 + a131;
  a131 = a0 * a130;
  a114 = a114 - a131;
  a131 = a114 * a0;
  a88 = a88 - a131;
  a131 = a48 * a128;
  a125 = a48 * a66;
  a131 = a131 + a125;
  a48 = a48 * a95;
  a131 = a131 + a48;
  a131 = a131 + a123;
  a123 = a69 * a41;
  a131 = a131 - a123;
  a123 = a88 * a131;
  a124 = a124 * a49;
  a114 = a114 * a17;
  a124 = a124 - a114;
  a128 = a128 * a103;
  a128 = a128 + a141;
  a66 = a103 * a66;
  a128 = a128 + a66;
  a103 = a103 * a95;
  a128 = a128 + a103;
  a69 = a69 * a8;
  a128 = a128 - a69;
  a69 = a124 * a128;
  a123 = a123 + a69;
  a108 = a108 - a123;
  a5 = a5 + a108;
  a123 = a27 + a34;
  a123 = a123 + a88;
  a69 = a5 / a123;
  a63 = a4 * a63;
  a103 = a32 * a35;
  a63 = a63 - a103;
  a22 = a63 * a22;
  a35 = a4 * a35;
  a76 = a32 * a76;
  a35 = a35 - a76;
  a21 = a35 * a21;
  a22 = a22 - a21;
  a117 = a49 * a117;
  a21 = a17 * a79;
  a117 = a117 - a21;
  a96 = a117 * a96;
  a79 = a49 * a79;
  a130 = a17 * a130;
  a79 = a79 - a130;
  a0 = a79 * a0;
  a96 = a96 - a0;
  a0 = a22 + a96;
  a0 = a0 / a123;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a101 = a101 + a16;
  a101 = a101 + a57;
  a52 = a4 * a52;
  a84 = a32 * a84;
  a52 = a52 - a84;
  a77 = a22 * a77;
  a63 = a63 * a4;
  a35 = a35 * a32;
  a63 = a63 - a35;
  a74 = a63 * a74;
  a77 = a77 + a74;
  a52 = a52 - a77;
  a101 = a101 + a52;
  a107 = a49 * a107;
  a138 = a17 * a138;
  a107 = a107 - a138;
  a131 = a96 * a131;
  a117 = a117 * a49;
  a79 = a79 * a17;
  a117 = a117 - a79;
  a128 = a117 * a128;
  a131 = a131 + a128;
  a107 = a107 - a131;
  a101 = a101 + a107;
  a131 = a0 * a5;
  a101 = a101 - a131;
  a27 = a27 + a63;
  a27 = a27 + a117;
  a131 = a0 * a0;
  a131 = a131 * a123;
  a27 = a27 - a131;
  a131 = a101 / a27;
  a63 = a29 * a63;
  a70 = a30 * a70;
  a63 = a63 - a70;
  a117 = a41 * a117;
  a124 = a8 * a124;
  a117 = a117 - a124;
  a124 = a63 + a117;
  a22 = a29 * a22;
  a34 = a30 * a34;
  a22 = a22 - a34;
  a96 = a41 * a96;
  a88 = a8 * a88;
  a96 = a96 - a88;
  a88 = a22 + a96;
  a88 = a88 / a123;
  a34 = a88 * a0;
  a34 = a34 * a123;
  a124 = a124 - a34;
  a124 = a124 / a27;
  a113 = a113 * a6;
  a113 = cd_vif0(a13, a113);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a113 = a113 - a13;
  a37 = a37 + a113;
  a52 = a29 * a52;
  a53 = a30 * a53;
  a52 = a52 - a53;
  a37 = a37 + a52;
  a107 = a41 * a107;
  a108 = a8 * a108;
  a107 = a107 - a108;
  a37 = a37 + a107;
  a5 = a88 * a5;
  a101 = a124 * a101;
  a5 = a5 + a101;
  a37 = a37 - a5;
  a63 = a63 * a29;
  a22 = a22 * a30;
  a63 = a63 - a22;
  a26 = a26 + a63;
  a117 = a117 * a41;
  a96 = a96 * a8;
  a117 = a117 - a96;
  a26 = a26 + a117;
  a117 = a88 * a88;
  a117 = a117 * a123;
  a123 = a124 * a124;
  a123 = a123 * a27;
  a117 = a117 + a123;
  a26 = a26 - a117;
  a37 = a37 / a26;
  a124 = a124 * a37;
  a131 = a131 - a124;
  a0 = a0 * a131;
  a88 = a88 * a37;
  a0 = a0 + a88;
  a69 = a69 - a0;
  a89 = a89 + a69;
  a89 = a2 * a89;
  a3 = a3 + a89;
  res[0][3] = a3;
  a154 = cd_splat(2.0) * a154;
  a129 = a129 + a154;
  a24 = cd_splat(2.0) * a24;
  a129 = a129 + a24;
  a129 = a129 + a131;
  a129 = a2 * a129;
  a25 = a25 + a129;
  res[0][4] = a25;
  a143 = cd_splat(2.0) * a143;
  a11 = a11 + a143;
  a104 = cd_splat(2.0) * a104;
  a11 = a11 + a104;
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
  cdv a64, a65, a66;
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
  a22 = arg[3][44];
  a21 = a21 * a22;
  a23 = arg[3][4];
  a21 = a21 * a23;
  a24 = arg[3][8];
  a25 = arg[3][45];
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
  a38 = a33 * a32;
  a38 = -a38;
  a38 = cd_splat(2.0) * a38;
  a39 = a29 * a8;
  a40 = a27 * a39;
  a41 = a38 * a40;
  a41 = a41 * a9;
  a21 = a21 - a41;
  a41 = a40 * a9;
  a41 = a41 * a36;
  a21 = a21 - a41;
  a41 = a26 * a29;
  a42 = a27 * a41;
  a43 = a7 * a36;
  a44 = a42 * a43;
  a21 = a21 - a44;
  a44 = a7 * a38;
  a45 = a42 * a44;
  a21 = a21 - a45;
  a39 = a28 * a39;
  a43 = a39 * a43;
  a21 = a21 - a43;
  a44 = a39 * a44;
  a21 = a21 - a44;
  a44 = a28 * a37;
  a44 = a26 * a44;
  a21 = a21 - a44;
  a43 = arg[3][17];
  a43 = a43 * a33;
  a21 = a21 + a43;
  a19 = a19 - a21;
  a21 = arg[3][6];
  a24 = a24 * a24;
  a14 = a14 * a14;
  a43 = a23 * a14;
  a45 = a24 * a43;
  a21 = a21 + a45;
  a20 = a20 * a20;
  a43 = a43 * a20;
  a21 = a21 + a43;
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
  a13 = a7 * a40;
  a11 = cd_splat(2.0) * a13;
  a21 = a21 - a11;
  a41 = a28 * a41;
  a11 = a7 * a41;
  a14 = cd_splat(2.0) * a11;
  a21 = a21 + a14;
  a14 = a9 * a42;
  a20 = cd_splat(2.0) * a14;
  a21 = a21 + a20;
  a20 = a9 * a39;
  a23 = cd_splat(2.0) * a20;
  a21 = a21 + a23;
  a23 = arg[3][7];
  a24 = a28 * a28;
  a26 = a26 * a26;
  a26 = a26 * a29;
  a43 = a24 * a26;
  a23 = a23 + a43;
  a43 = a27 * a27;
  a26 = a26 * a43;
  a23 = a23 + a26;
  a26 = a8 * a8;
  a26 = a29 * a26;
  a24 = a24 * a26;
  a23 = a23 + a24;
  a43 = a43 * a26;
  a23 = a23 + a43;
  a21 = a21 + a23;
  a43 = arg[3][19];
  a21 = a21 + a43;
  a43 = arg[2][0];
  a26 = cd_splat(0.0);
  a24 = arg[4][0];
  a45 = arg[4][4];
  a46 = a2 * a45;
  a47 = arg[4][5];
  a48 = a1 * a47;
  a46 = a46 - a48;
  a48 = a0 + a46;
  a49 = arg[4][2];
  a48 = a48 - a49;
  a48 = a24 * a48;
  a49 = arg[4][1];
  a45 = a1 * a45;
  a47 = a2 * a47;
  a45 = a45 + a47;
  a47 = a10 + a45;
  a50 = arg[4][3];
  a47 = a47 - a50;
  a47 = a49 * a47;
  a48 = a48 + a47;
  a47 = -a48;
  a47 = cd_b2d(a26 < a47);
  a50 = arg[4][6];
  a50 = a50 * a48;
  a48 = arg[4][7];
  a51 = a31 * a45;
  a51 = a30 - a51;
  a51 = a24 * a51;
  a52 = a31 * a46;
  a52 = a35 + a52;
  a52 = a49 * a52;
  a51 = a51 + a52;
  a48 = a48 * a51;
  a50 = a50 + a48;
  a50 = -a50;
  a26 = cd_vfmax(a26, a50);
  a24 = a26 * a24;
  a50 = cd_vif0(a47, a24);
  a43 = a43 + a50;
  a50 = arg[3][42];
  a48 = a50 * a22;
  a43 = a43 + a48;
  a48 = a18 * a19;
  a51 = arg[1][1];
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
  a40 = a9 * a40;
  a17 = a17 + a40;
  a41 = a9 * a41;
  a17 = a17 - a41;
  a7 = a7 * a33;
  a42 = a42 * a7;
  a17 = a17 + a42;
  a39 = a39 * a7;
  a17 = a17 + a39;
  a17 = a17 - a44;
  a44 = arg[3][18];
  a44 = a44 * a32;
  a17 = a17 - a44;
  a51 = a51 - a17;
  a17 = a6 * a51;
  a48 = a48 - a17;
  a17 = a18 * a21;
  a11 = a11 - a13;
  a11 = a11 + a14;
  a11 = a11 + a20;
  a11 = a11 + a23;
  a20 = a6 * a11;
  a17 = a17 - a20;
  a20 = a17 * a18;
  a14 = a18 * a11;
  a13 = arg[3][20];
  a23 = a23 + a13;
  a13 = a6 * a23;
  a14 = a14 - a13;
  a13 = a14 * a6;
  a20 = a20 - a13;
  a13 = a12 * a38;
  a44 = a12 * a33;
  a13 = a13 + a44;
  a12 = a12 * a36;
  a13 = a13 + a12;
  a13 = a13 + a7;
  a7 = a31 * a31;
  a12 = a7 * a4;
  a44 = a13 - a12;
  a32 = a20 * a44;
  a17 = a17 * a34;
  a14 = a14 * a5;
  a17 = a17 - a14;
  a38 = a38 * a15;
  a38 = a38 + a9;
  a33 = a15 * a33;
  a38 = a38 + a33;
  a15 = a15 * a36;
  a38 = a38 + a15;
  a15 = a7 * a3;
  a36 = a38 - a15;
  a33 = a17 * a36;
  a32 = a32 + a33;
  a48 = a48 - a32;
  a43 = a43 + a48;
  a32 = arg[3][33];
  a33 = a2 * a32;
  a9 = arg[3][34];
  a14 = a1 * a9;
  a33 = a33 - a14;
  a0 = a0 + a33;
  a14 = arg[3][21];
  a0 = a0 - a14;
  a14 = arg[3][23];
  a39 = arg[3][24];
  a42 = a0 * a0;
  a1 = a1 * a32;
  a2 = a2 * a9;
  a1 = a1 + a2;
  a10 = a10 + a1;
  a2 = arg[3][22];
  a10 = a10 - a2;
  a2 = a10 * a10;
  a42 = a42 + a2;
  a2 = a14 * a14;
  a9 = a42 - a2;
  a32 = a39 * a39;
  a9 = a9 - a32;
  a32 = cd_splat(2.0) * a14;
  a32 = a32 * a39;
  a9 = a9 / a32;
  a32 = a39 * a9;
  a32 = a14 + a32;
  a41 = a32 * a0;
  a40 = arg[3][37];
  a9 = a9 * a9;
  a16 = a16 - a9;
  a16 = cd_vsqrt(a16);
  a40 = a40 * a16;
  a40 = a39 * a40;
  a16 = a40 * a10;
  a41 = a41 + a16;
  a41 = a41 / a42;
  a16 = a14 * a41;
  a16 = a0 - a16;
  a32 = a32 * a10;
  a40 = a40 * a0;
  a32 = a32 - a40;
  a32 = a32 / a42;
  a42 = a14 * a32;
  a40 = a10 - a42;
  a9 = a40 * a0;
  a8 = a10 * a16;
  a9 = a9 - a8;
  a8 = a16 / a9;
  a27 = arg[1][2];
  a37 = arg[3][30];
  a28 = a41 * a37;
  a28 = a28 * a22;
  a29 = arg[3][25];
  a28 = a28 * a29;
  a52 = arg[3][29];
  a53 = a25 * a29;
  a53 = a52 * a53;
  a53 = a41 * a53;
  a28 = a28 - a53;
  a53 = a16 / a39;
  a54 = cd_splat(2.0) * a53;
  a55 = arg[3][31];
  a54 = a54 * a55;
  a54 = a54 * a14;
  a56 = arg[3][26];
  a54 = a54 * a56;
  a54 = a54 * a32;
  a57 = a31 * a1;
  a30 = a30 - a57;
  a57 = a8 * a30;
  a58 = a40 / a9;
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
  a28 = a28 - a54;
  a54 = a53 * a55;
  a54 = a54 * a14;
  a54 = a54 * a56;
  a54 = a54 * a32;
  a35 = a30 * a30;
  a54 = a54 * a35;
  a28 = a28 + a54;
  a54 = arg[3][32];
  a9 = a53 * a54;
  a31 = a9 * a22;
  a31 = a31 * a56;
  a28 = a28 + a31;
  a31 = a52 * a22;
  a31 = a31 * a29;
  a31 = a31 * a32;
  a28 = a28 + a31;
  a31 = a37 * a25;
  a31 = a31 * a29;
  a31 = a31 * a32;
  a28 = a28 + a31;
  a31 = a55 * a22;
  a31 = a31 * a56;
  a39 = a40 / a39;
  a31 = a31 * a39;
  a28 = a28 + a31;
  a31 = a54 * a25;
  a31 = a31 * a56;
  a31 = a31 * a39;
  a28 = a28 + a31;
  a31 = a22 * a14;
  a31 = a31 * a56;
  a31 = a31 * a32;
  a28 = a28 + a31;
  a14 = a41 * a14;
  a31 = a25 * a56;
  a59 = a14 * a31;
  a28 = a28 - a59;
  a59 = a57 * a30;
  a59 = -a59;
  a59 = cd_splat(2.0) * a59;
  a60 = a56 * a39;
  a61 = a54 * a60;
  a62 = a59 * a61;
  a62 = a62 * a42;
  a28 = a28 - a62;
  a62 = a61 * a42;
  a62 = a62 * a35;
  a28 = a28 - a62;
  a62 = a53 * a56;
  a63 = a54 * a62;
  a64 = a14 * a35;
  a65 = a63 * a64;
  a28 = a28 - a65;
  a65 = a14 * a59;
  a66 = a63 * a65;
  a28 = a28 - a66;
  a60 = a55 * a60;
  a64 = a60 * a64;
  a28 = a28 - a64;
  a65 = a60 * a65;
  a28 = a28 - a65;
  a65 = a55 * a31;
  a65 = a53 * a65;
  a28 = a28 - a65;
  a64 = arg[3][38];
  a64 = a64 * a57;
  a28 = a28 + a64;
  a27 = a27 - a28;
  a28 = a8 * a27;
  a64 = arg[1][3];
  a22 = a22 * a56;
  a9 = a9 * a22;
  a22 = a55 * a22;
  a22 = a39 * a22;
  a9 = a9 + a22;
  a31 = a54 * a31;
  a31 = a39 * a31;
  a9 = a9 + a31;
  a57 = a57 * a57;
  a31 = a42 * a57;
  a22 = a31 * a61;
  a9 = a9 + a22;
  a62 = a55 * a62;
  a22 = a31 * a62;
  a9 = a9 - a22;
  a22 = a14 * a57;
  a66 = a63 * a22;
  a9 = a9 + a66;
  a66 = a60 * a22;
  a9 = a9 + a66;
  a9 = a9 - a65;
  a65 = arg[3][39];
  a65 = a65 * a30;
  a9 = a9 - a65;
  a64 = a64 - a9;
  a9 = a0 * a64;
  a28 = a28 - a9;
  a9 = arg[3][27];
  a52 = a52 * a52;
  a41 = a41 * a41;
  a65 = a29 * a41;
  a30 = a52 * a65;
  a9 = a9 + a30;
  a37 = a37 * a37;
  a65 = a65 * a37;
  a9 = a9 + a65;
  a32 = a32 * a32;
  a29 = a29 * a32;
  a52 = a52 * a29;
  a9 = a9 + a52;
  a37 = a37 * a29;
  a9 = a9 + a37;
  a2 = a2 * a56;
  a41 = a41 * a2;
  a9 = a9 + a41;
  a32 = a32 * a2;
  a9 = a9 + a32;
  a61 = a14 * a61;
  a32 = cd_splat(2.0) * a61;
  a9 = a9 - a32;
  a14 = a14 * a62;
  a62 = cd_splat(2.0) * a14;
  a9 = a9 + a62;
  a63 = a42 * a63;
  a62 = cd_splat(2.0) * a63;
  a9 = a9 + a62;
  a42 = a42 * a60;
  a60 = cd_splat(2.0) * a42;
  a9 = a9 + a60;
  a60 = arg[3][28];
  a55 = a55 * a55;
  a53 = a53 * a53;
  a53 = a53 * a56;
  a62 = a55 * a53;
  a60 = a60 + a62;
  a54 = a54 * a54;
  a53 = a53 * a54;
  a60 = a60 + a53;
  a39 = a39 * a39;
  a56 = a56 * a39;
  a55 = a55 * a56;
  a60 = a60 + a55;
  a54 = a54 * a56;
  a60 = a60 + a54;
  a9 = a9 + a60;
  a54 = arg[3][40];
  a9 = a9 + a54;
  a54 = a8 * a9;
  a14 = a14 - a61;
  a14 = a14 + a63;
  a14 = a14 + a42;
  a14 = a14 + a60;
  a42 = a0 * a14;
  a54 = a54 - a42;
  a42 = a54 * a8;
  a63 = a8 * a14;
  a61 = arg[3][41];
  a60 = a60 + a61;
  a61 = a0 * a60;
  a63 = a63 - a61;
  a61 = a63 * a0;
  a42 = a42 - a61;
  a61 = a16 * a59;
  a56 = a16 * a57;
  a61 = a61 + a56;
  a16 = a16 * a35;
  a61 = a61 + a16;
  a61 = a61 + a22;
  a22 = a7 * a33;
  a16 = a61 - a22;
  a56 = a42 * a16;
  a54 = a54 * a58;
  a63 = a63 * a10;
  a54 = a54 - a63;
  a59 = a59 * a40;
  a59 = a59 + a31;
  a57 = a40 * a57;
  a59 = a59 + a57;
  a40 = a40 * a35;
  a59 = a59 + a40;
  a7 = a7 * a1;
  a40 = a59 - a7;
  a35 = a54 * a40;
  a56 = a56 + a35;
  a28 = a28 - a56;
  a43 = a43 + a28;
  a56 = a50 + a20;
  a56 = a56 + a42;
  a35 = a43 / a56;
  a57 = a34 * a21;
  a31 = a5 * a11;
  a57 = a57 - a31;
  a31 = a57 * a18;
  a63 = a34 * a11;
  a55 = a5 * a23;
  a63 = a63 - a55;
  a55 = a63 * a6;
  a31 = a31 - a55;
  a55 = a58 * a9;
  a39 = a10 * a14;
  a55 = a55 - a39;
  a39 = a55 * a8;
  a53 = a58 * a14;
  a62 = a10 * a60;
  a53 = a53 - a62;
  a62 = a53 * a0;
  a39 = a39 - a62;
  a62 = a31 + a39;
  a62 = a62 / a56;
  a32 = arg[2][1];
  a26 = a26 * a49;
  a49 = cd_vif0(a47, a26);
  a32 = a32 + a49;
  a25 = a50 * a25;
  a32 = a32 + a25;
  a25 = a34 * a19;
  a49 = a5 * a51;
  a25 = a25 - a49;
  a44 = a31 * a44;
  a57 = a57 * a34;
  a63 = a63 * a5;
  a57 = a57 - a63;
  a36 = a57 * a36;
  a44 = a44 + a36;
  a25 = a25 - a44;
  a32 = a32 + a25;
  a44 = a58 * a27;
  a36 = a10 * a64;
  a44 = a44 - a36;
  a16 = a39 * a16;
  a55 = a55 * a58;
  a53 = a53 * a10;
  a55 = a55 - a53;
  a40 = a55 * a40;
  a16 = a16 + a40;
  a44 = a44 - a16;
  a32 = a32 + a44;
  a16 = a62 * a43;
  a32 = a32 - a16;
  a50 = a50 + a57;
  a50 = a50 + a55;
  a16 = a62 * a62;
  a16 = a16 * a56;
  a50 = a50 - a16;
  a16 = a32 / a50;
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
  a39 = a33 * a39;
  a42 = a1 * a42;
  a39 = a39 - a42;
  a42 = a31 + a39;
  a42 = a42 / a56;
  a20 = a42 * a62;
  a20 = a20 * a56;
  a54 = a54 - a20;
  a54 = a54 / a50;
  a20 = arg[2][2];
  a46 = a46 * a26;
  a46 = cd_vif0(a47, a46);
  a45 = a45 * a24;
  a47 = cd_vif0(a47, a45);
  a46 = a46 - a47;
  a20 = a20 + a46;
  a25 = a4 * a25;
  a48 = a3 * a48;
  a25 = a25 - a48;
  a20 = a20 + a25;
  a44 = a33 * a44;
  a28 = a1 * a28;
  a44 = a44 - a28;
  a20 = a20 + a44;
  a43 = a42 * a43;
  a32 = a54 * a32;
  a43 = a43 + a32;
  a20 = a20 - a43;
  a43 = arg[3][43];
  a57 = a57 * a4;
  a31 = a31 * a3;
  a57 = a57 - a31;
  a43 = a43 + a57;
  a55 = a55 * a33;
  a39 = a39 * a1;
  a55 = a55 - a39;
  a43 = a43 + a55;
  a55 = a42 * a42;
  a55 = a55 * a56;
  a56 = a54 * a54;
  a56 = a56 * a50;
  a55 = a55 + a56;
  a43 = a43 - a55;
  a20 = a20 / a43;
  a54 = a54 * a20;
  a16 = a16 - a54;
  a62 = a62 * a16;
  a42 = a42 * a20;
  a62 = a62 + a42;
  a35 = a35 - a62;
  a3 = a3 * a20;
  a3 = a35 - a3;
  a3 = a3 - a12;
  a3 = a3 + a13;
  a13 = a18 * a3;
  a4 = a4 * a20;
  a4 = a16 + a4;
  a4 = a4 - a15;
  a4 = a4 + a38;
  a38 = a34 * a4;
  a13 = a13 + a38;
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
  a51 = a51 - a11;
  a6 = a6 * a51;
  a18 = a18 - a6;
  res[0][0] = a18;
  a34 = a34 * a19;
  a5 = a5 * a51;
  a34 = a34 - a5;
  res[0][1] = a34;
  a1 = a1 * a20;
  a35 = a35 - a1;
  a35 = a35 - a22;
  a35 = a35 + a61;
  a61 = a8 * a35;
  a33 = a33 * a20;
  a16 = a16 + a33;
  a16 = a16 - a7;
  a16 = a16 + a59;
  a59 = a58 * a16;
  a61 = a61 + a59;
  a9 = a9 * a61;
  a35 = a0 * a35;
  a16 = a10 * a16;
  a35 = a35 + a16;
  a16 = a14 * a35;
  a9 = a9 - a16;
  a27 = a27 - a9;
  a8 = a8 * a27;
  a14 = a14 * a61;
  a60 = a60 * a35;
  a14 = a14 - a60;
  a64 = a64 - a14;
  a0 = a0 * a64;
  a8 = a8 - a0;
  res[0][2] = a8;
  a58 = a58 * a27;
  a10 = a10 * a64;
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
  cdv a176, a177, a178, a179;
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
  a17 = arg[4][23];
  a23 = arg[4][24];
  a25 = arg[4][33];
  a26 = a4 * a25;
  a27 = arg[4][34];
  a28 = a7 * a27;
  a26 = a26 - a28;
  a28 = a2 + a26;
  a29 = arg[4][21];
  a30 = a28 - a29;
  a31 = a30 * a30;
  a25 = a7 * a25;
  a27 = a4 * a27;
  a25 = a25 + a27;
  a27 = a13 + a25;
  a32 = arg[4][22];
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
  a38 = arg[4][37];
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
  a54 = arg[4][44];
  a55 = a53 * a54;
  a56 = arg[4][4];
  a55 = a55 * a56;
  a57 = arg[4][8];
  a58 = arg[4][45];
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
  a70 = a42 * a41;
  a71 = -a70;
  a71 = cd_splat(2.0) * a71;
  a72 = a64 * a68;
  a73 = a62 * a72;
  a74 = a71 * a73;
  a74 = a74 * a22;
  a55 = a55 - a74;
  a74 = a73 * a22;
  a74 = a74 * a65;
  a55 = a55 - a74;
  a74 = a61 * a64;
  a75 = a62 * a74;
  a76 = a67 * a65;
  a77 = a75 * a76;
  a55 = a55 - a77;
  a77 = a67 * a71;
  a78 = a75 * a77;
  a55 = a55 - a78;
  a72 = a63 * a72;
  a76 = a72 * a76;
  a55 = a55 - a76;
  a77 = a72 * a77;
  a55 = a55 - a77;
  a77 = a63 * a69;
  a76 = a61 * a77;
  a55 = a55 - a76;
  a78 = arg[4][17];
  a78 = a78 * a42;
  a55 = a55 + a78;
  a52 = a52 - a55;
  a55 = arg[4][6];
  a78 = a57 * a57;
  a79 = a18 * a18;
  a80 = a56 * a79;
  a81 = a78 * a80;
  a82 = a55 + a81;
  a83 = a47 * a47;
  a80 = a80 * a83;
  a82 = a82 + a80;
  a84 = a19 * a19;
  a85 = a56 * a84;
  a78 = a78 * a85;
  a82 = a82 + a78;
  a83 = a83 * a85;
  a82 = a82 + a83;
  a16 = a16 * a64;
  a79 = a79 * a16;
  a82 = a82 + a79;
  a84 = a84 * a16;
  a82 = a82 + a84;
  a16 = a67 * a73;
  a85 = cd_splat(2.0) * a16;
  a82 = a82 - a85;
  a74 = a63 * a74;
  a85 = a67 * a74;
  a86 = cd_splat(2.0) * a85;
  a82 = a82 + a86;
  a86 = a22 * a75;
  a87 = cd_splat(2.0) * a86;
  a82 = a82 + a87;
  a87 = a22 * a72;
  a88 = cd_splat(2.0) * a87;
  a82 = a82 + a88;
  a88 = arg[4][7];
  a89 = a63 * a63;
  a90 = a61 * a61;
  a90 = a90 * a64;
  a91 = a89 * a90;
  a92 = a88 + a91;
  a93 = a62 * a62;
  a90 = a90 * a93;
  a92 = a92 + a90;
  a94 = a68 * a68;
  a94 = a64 * a94;
  a89 = a89 * a94;
  a92 = a92 + a89;
  a93 = a93 * a94;
  a92 = a92 + a93;
  a82 = a82 + a92;
  a94 = arg[4][19];
  a82 = a82 + a94;
  a95 = arg[3][0];
  a96 = cd_splat(0.0);
  a97 = arg[5][0];
  a98 = arg[5][4];
  a99 = a4 * a98;
  a100 = arg[5][5];
  a101 = a7 * a100;
  a99 = a99 - a101;
  a101 = a2 + a99;
  a102 = arg[5][2];
  a102 = a101 - a102;
  a102 = a97 * a102;
  a103 = arg[5][1];
  a7 = a7 * a98;
  a4 = a4 * a100;
  a7 = a7 + a4;
  a4 = a13 + a7;
  a100 = arg[5][3];
  a100 = a4 - a100;
  a100 = a103 * a100;
  a102 = a102 + a100;
  a100 = -a102;
  a98 = cd_b2d(a96 < a100);
  a104 = arg[5][6];
  a104 = a104 * a102;
  a102 = arg[5][7];
  a105 = a40 * a7;
  a105 = a39 - a105;
  a105 = a97 * a105;
  a106 = a40 * a99;
  a106 = a44 + a106;
  a106 = a103 * a106;
  a105 = a105 + a106;
  a102 = a102 * a105;
  a104 = a104 + a102;
  a104 = -a104;
  a104 = cd_vfmax(a96, a104);
  a97 = a104 * a97;
  a102 = cd_vif0(a98, a97);
  a95 = a95 + a102;
  a105 = arg[4][42];
  a106 = a105 * a54;
  a95 = a95 + a106;
  a106 = a21 * a52;
  a107 = arg[2][1];
  a108 = a54 * a64;
  a66 = a66 * a108;
  a63 = a63 * a108;
  a109 = a68 * a63;
  a66 = a66 + a109;
  a109 = a62 * a69;
  a110 = a68 * a109;
  a66 = a66 + a110;
  a42 = a42 * a42;
  a110 = a22 * a42;
  a111 = a110 * a73;
  a66 = a66 + a111;
  a111 = a110 * a74;
  a66 = a66 - a111;
  a111 = a67 * a42;
  a112 = a75 * a111;
  a66 = a66 + a112;
  a112 = a72 * a111;
  a66 = a66 + a112;
  a66 = a66 - a76;
  a76 = arg[4][18];
  a76 = a76 * a41;
  a66 = a66 - a76;
  a107 = a107 - a66;
  a66 = a11 * a107;
  a106 = a106 - a66;
  a66 = a21 * a82;
  a76 = a85 - a16;
  a76 = a76 + a86;
  a76 = a76 + a87;
  a76 = a76 + a92;
  a41 = a11 * a76;
  a66 = a66 - a41;
  a41 = a66 * a21;
  a112 = a21 * a76;
  a113 = arg[4][20];
  a92 = a92 + a113;
  a114 = a11 * a92;
  a112 = a112 - a114;
  a114 = a112 * a11;
  a41 = a41 - a114;
  a114 = a3 * a71;
  a115 = a3 * a42;
  a114 = a114 + a115;
  a3 = a3 * a65;
  a114 = a114 + a3;
  a114 = a114 + a111;
  a40 = a40 * a40;
  a3 = a40 * a6;
  a115 = a114 - a3;
  a116 = a41 * a115;
  a66 = a66 * a43;
  a112 = a112 * a15;
  a66 = a66 - a112;
  a71 = a71 * a35;
  a71 = a71 + a110;
  a112 = a35 * a42;
  a71 = a71 + a112;
  a35 = a35 * a65;
  a71 = a71 + a35;
  a35 = a40 * a5;
  a112 = a71 - a35;
  a117 = a66 * a112;
  a116 = a116 + a117;
  a106 = a106 - a116;
  a95 = a95 + a106;
  a116 = arg[2][2];
  a117 = arg[4][30];
  a118 = a36 * a117;
  a119 = a118 * a54;
  a120 = arg[4][25];
  a119 = a119 * a120;
  a121 = arg[4][29];
  a122 = a58 * a120;
  a123 = a121 * a122;
  a124 = a36 * a123;
  a119 = a119 - a124;
  a124 = a45 / a23;
  a125 = cd_splat(2.0) * a124;
  a126 = arg[4][31];
  a125 = a125 * a126;
  a125 = a125 * a17;
  a127 = arg[4][26];
  a125 = a125 * a127;
  a125 = a125 * a37;
  a125 = a125 * a50;
  a125 = a125 * a49;
  a119 = a119 - a125;
  a125 = a124 * a126;
  a125 = a125 * a17;
  a125 = a125 * a127;
  a125 = a125 * a37;
  a128 = a49 * a49;
  a125 = a125 * a128;
  a119 = a119 + a125;
  a125 = arg[4][32];
  a129 = a124 * a125;
  a130 = a129 * a54;
  a130 = a130 * a127;
  a119 = a119 + a130;
  a130 = a121 * a54;
  a130 = a130 * a120;
  a130 = a130 * a37;
  a119 = a119 + a130;
  a130 = a117 * a58;
  a130 = a130 * a120;
  a130 = a130 * a37;
  a119 = a119 + a130;
  a130 = a126 * a54;
  a130 = a130 * a127;
  a131 = a46 / a23;
  a130 = a130 * a131;
  a119 = a119 + a130;
  a130 = a125 * a58;
  a130 = a130 * a127;
  a130 = a130 * a131;
  a119 = a119 + a130;
  a130 = a54 * a17;
  a130 = a130 * a127;
  a130 = a130 * a37;
  a119 = a119 + a130;
  a130 = a36 * a17;
  a132 = a58 * a127;
  a133 = a130 * a132;
  a119 = a119 - a133;
  a133 = a50 * a49;
  a134 = -a133;
  a134 = cd_splat(2.0) * a134;
  a135 = a127 * a131;
  a136 = a125 * a135;
  a137 = a134 * a136;
  a137 = a137 * a24;
  a119 = a119 - a137;
  a137 = a136 * a24;
  a137 = a137 * a128;
  a119 = a119 - a137;
  a137 = a124 * a127;
  a138 = a125 * a137;
  a139 = a130 * a128;
  a140 = a138 * a139;
  a119 = a119 - a140;
  a140 = a130 * a134;
  a141 = a138 * a140;
  a119 = a119 - a141;
  a135 = a126 * a135;
  a139 = a135 * a139;
  a119 = a119 - a139;
  a140 = a135 * a140;
  a119 = a119 - a140;
  a140 = a126 * a132;
  a139 = a124 * a140;
  a119 = a119 - a139;
  a141 = arg[4][38];
  a141 = a141 * a50;
  a119 = a119 + a141;
  a116 = a116 - a119;
  a119 = a48 * a116;
  a141 = arg[2][3];
  a142 = a54 * a127;
  a129 = a129 * a142;
  a143 = a126 * a142;
  a144 = a131 * a143;
  a129 = a129 + a144;
  a144 = a125 * a132;
  a145 = a131 * a144;
  a129 = a129 + a145;
  a50 = a50 * a50;
  a145 = a24 * a50;
  a146 = a145 * a136;
  a129 = a129 + a146;
  a137 = a126 * a137;
  a146 = a145 * a137;
  a129 = a129 - a146;
  a146 = a130 * a50;
  a147 = a138 * a146;
  a129 = a129 + a147;
  a147 = a135 * a146;
  a129 = a129 + a147;
  a129 = a129 - a139;
  a139 = arg[4][39];
  a139 = a139 * a49;
  a129 = a129 - a139;
  a141 = a141 - a129;
  a129 = a30 * a141;
  a119 = a119 - a129;
  a129 = arg[4][27];
  a139 = a121 * a121;
  a49 = a36 * a36;
  a147 = a120 * a49;
  a148 = a139 * a147;
  a149 = a129 + a148;
  a150 = a117 * a117;
  a147 = a147 * a150;
  a149 = a149 + a147;
  a151 = a37 * a37;
  a152 = a120 * a151;
  a139 = a139 * a152;
  a149 = a149 + a139;
  a150 = a150 * a152;
  a149 = a149 + a150;
  a34 = a34 * a127;
  a49 = a49 * a34;
  a149 = a149 + a49;
  a151 = a151 * a34;
  a149 = a149 + a151;
  a34 = a130 * a136;
  a152 = cd_splat(2.0) * a34;
  a149 = a149 - a152;
  a152 = a130 * a137;
  a153 = cd_splat(2.0) * a152;
  a149 = a149 + a153;
  a153 = a24 * a138;
  a154 = cd_splat(2.0) * a153;
  a149 = a149 + a154;
  a154 = a24 * a135;
  a155 = cd_splat(2.0) * a154;
  a149 = a149 + a155;
  a155 = arg[4][28];
  a126 = a126 * a126;
  a156 = a124 * a124;
  a156 = a156 * a127;
  a157 = a126 * a156;
  a158 = a155 + a157;
  a159 = a125 * a125;
  a156 = a156 * a159;
  a158 = a158 + a156;
  a160 = a131 * a131;
  a160 = a127 * a160;
  a126 = a126 * a160;
  a158 = a158 + a126;
  a159 = a159 * a160;
  a158 = a158 + a159;
  a149 = a149 + a158;
  a160 = arg[4][40];
  a149 = a149 + a160;
  a161 = a48 * a149;
  a162 = a152 - a34;
  a162 = a162 + a153;
  a162 = a162 + a154;
  a162 = a162 + a158;
  a163 = a30 * a162;
  a161 = a161 - a163;
  a163 = a161 * a48;
  a164 = a48 * a162;
  a165 = arg[4][41];
  a158 = a158 + a165;
  a166 = a30 * a158;
  a164 = a164 - a166;
  a166 = a164 * a30;
  a163 = a163 - a166;
  a166 = a45 * a134;
  a167 = a45 * a50;
  a166 = a166 + a167;
  a45 = a45 * a128;
  a166 = a166 + a45;
  a166 = a166 + a146;
  a45 = a40 * a26;
  a167 = a166 - a45;
  a168 = a163 * a167;
  a161 = a161 * a51;
  a164 = a164 * a33;
  a161 = a161 - a164;
  a134 = a134 * a46;
  a134 = a134 + a145;
  a164 = a46 * a50;
  a134 = a134 + a164;
  a46 = a46 * a128;
  a134 = a134 + a46;
  a46 = a40 * a25;
  a164 = a134 - a46;
  a169 = a161 * a164;
  a168 = a168 + a169;
  a119 = a119 - a168;
  a95 = a95 + a119;
  a168 = a105 + a41;
  a168 = a168 + a163;
  a169 = a95 / a168;
  a170 = a43 * a82;
  a171 = a15 * a76;
  a170 = a170 - a171;
  a171 = a170 * a21;
  a172 = a43 * a76;
  a173 = a15 * a92;
  a172 = a172 - a173;
  a173 = a172 * a11;
  a171 = a171 - a173;
  a173 = a51 * a149;
  a174 = a33 * a162;
  a173 = a173 - a174;
  a174 = a173 * a48;
  a175 = a51 * a162;
  a176 = a33 * a158;
  a175 = a175 - a176;
  a176 = a175 * a30;
  a174 = a174 - a176;
  a176 = a171 + a174;
  a176 = a176 / a168;
  a177 = arg[3][1];
  a104 = a104 * a103;
  a103 = cd_vif0(a98, a104);
  a177 = a177 + a103;
  a178 = a105 * a58;
  a177 = a177 + a178;
  a178 = a43 * a52;
  a179 = a15 * a107;
  a178 = a178 - a179;
  a115 = a171 * a115;
  a170 = a170 * a43;
  a172 = a172 * a15;
  a170 = a170 - a172;
  a112 = a170 * a112;
  a115 = a115 + a112;
  a178 = a178 - a115;
  a177 = a177 + a178;
  a115 = a51 * a116;
  a112 = a33 * a141;
  a115 = a115 - a112;
  a167 = a174 * a167;
  a173 = a173 * a51;
  a175 = a175 * a33;
  a173 = a173 - a175;
  a164 = a173 * a164;
  a167 = a167 + a164;
  a115 = a115 - a167;
  a177 = a177 + a115;
  a167 = a176 * a95;
  a177 = a177 - a167;
  a167 = a105 + a170;
  a167 = a167 + a173;
  a164 = a176 * a176;
  a164 = a164 * a168;
  a167 = a167 - a164;
  a164 = a177 / a167;
  a170 = a6 * a170;
  a66 = a5 * a66;
  a170 = a170 - a66;
  a173 = a26 * a173;
  a161 = a25 * a161;
  a173 = a173 - a161;
  a161 = a170 + a173;
  a171 = a6 * a171;
  a41 = a5 * a41;
  a171 = a171 - a41;
  a174 = a26 * a174;
  a163 = a25 * a163;
  a174 = a174 - a163;
  a163 = a171 + a174;
  a163 = a163 / a168;
  a41 = a163 * a176;
  a41 = a41 * a168;
  a161 = a161 - a41;
  a161 = a161 / a167;
  a41 = arg[3][2];
  a99 = a99 * a104;
  a99 = cd_vif0(a98, a99);
  a7 = a7 * a97;
  a98 = cd_vif0(a98, a7);
  a99 = a99 - a98;
  a41 = a41 + a99;
  a178 = a6 * a178;
  a106 = a5 * a106;
  a178 = a178 - a106;
  a41 = a41 + a178;
  a115 = a26 * a115;
  a119 = a25 * a119;
  a115 = a115 - a119;
  a41 = a41 + a115;
  a95 = a163 * a95;
  a177 = a161 * a177;
  a95 = a95 + a177;
  a41 = a41 - a95;
  a95 = arg[4][43];
  a170 = a170 * a6;
  a171 = a171 * a5;
  a170 = a170 - a171;
  a170 = a95 + a170;
  a173 = a173 * a26;
  a174 = a174 * a25;
  a173 = a173 - a174;
  a170 = a170 + a173;
  a173 = a163 * a163;
  a173 = a173 * a168;
  a168 = a161 * a161;
  a168 = a168 * a167;
  a173 = a173 + a168;
  a170 = a170 - a173;
  a41 = a41 / a170;
  a161 = a161 * a41;
  a164 = a164 - a161;
  a176 = a176 * a164;
  a163 = a163 * a41;
  a176 = a176 + a163;
  a169 = a169 - a176;
  a176 = a5 * a41;
  a176 = a169 - a176;
  a176 = a176 - a3;
  a176 = a176 + a114;
  a114 = a21 * a176;
  a3 = a6 * a41;
  a3 = a164 + a3;
  a3 = a3 - a35;
  a3 = a3 + a71;
  a71 = a43 * a3;
  a114 = a114 + a71;
  a82 = a82 * a114;
  a176 = a11 * a176;
  a3 = a15 * a3;
  a176 = a176 + a3;
  a3 = a76 * a176;
  a82 = a82 - a3;
  a52 = a52 - a82;
  a21 = a21 * a52;
  a76 = a76 * a114;
  a92 = a92 * a176;
  a76 = a76 - a92;
  a107 = a107 - a76;
  a11 = a11 * a107;
  a21 = a21 - a11;
  res[0][14] = a21;
  a43 = a43 * a52;
  a15 = a15 * a107;
  a43 = a43 - a15;
  res[0][15] = a43;
  a15 = a25 * a41;
  a169 = a169 - a15;
  a169 = a169 - a45;
  a169 = a169 + a166;
  a166 = a48 * a169;
  a41 = a26 * a41;
  a164 = a164 + a41;
  a164 = a164 - a46;
  a164 = a164 + a134;
  a134 = a51 * a164;
  a166 = a166 + a134;
  a149 = a149 * a166;
  a169 = a30 * a169;
  a164 = a33 * a164;
  a169 = a169 + a164;
  a164 = a162 * a169;
  a149 = a149 - a164;
  a116 = a116 - a149;
  a48 = a48 * a116;
  a162 = a162 * a166;
  a158 = a158 * a169;
  a162 = a162 - a158;
  a141 = a141 - a162;
  a30 = a30 * a141;
  a48 = a48 - a30;
  res[0][16] = a48;
  a51 = a51 * a116;
  a33 = a33 * a141;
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
  a25 = a48 * a105;
  a39 = a39 * a39;
  a44 = a44 * a44;
  a39 = a39 + a44;
  a25 = a25 * a39;
  a95 = a48 * a95;
  a95 = a95 * a40;
  a25 = a25 + a95;
  a2 = a54 * a2;
  a13 = a58 * a13;
  a2 = a2 + a13;
  a105 = a105 * a2;
  a25 = a25 - a105;
  a105 = a48 * a42;
  a55 = a55 * a105;
  a2 = a88 * a105;
  a55 = a55 + a2;
  a2 = a48 * a65;
  a13 = a88 * a2;
  a55 = a55 + a13;
  a88 = a88 * a70;
  a55 = a55 - a88;
  a75 = a110 * a75;
  a55 = a55 + a75;
  a110 = a110 * a72;
  a55 = a55 + a110;
  a81 = a81 * a105;
  a55 = a55 + a81;
  a80 = a80 * a105;
  a55 = a55 + a80;
  a78 = a78 * a105;
  a55 = a55 + a78;
  a83 = a83 * a105;
  a55 = a55 + a83;
  a79 = a79 * a105;
  a55 = a55 + a79;
  a84 = a84 * a105;
  a55 = a55 + a84;
  a73 = a73 * a111;
  a55 = a55 - a73;
  a16 = a16 * a70;
  a55 = a55 + a16;
  a74 = a74 * a111;
  a55 = a55 + a74;
  a85 = a85 * a70;
  a55 = a55 - a85;
  a86 = a86 * a70;
  a55 = a55 - a86;
  a87 = a87 * a70;
  a55 = a55 - a87;
  a87 = a91 * a105;
  a55 = a55 + a87;
  a87 = a91 * a2;
  a55 = a55 + a87;
  a91 = a91 * a70;
  a55 = a55 - a91;
  a91 = a90 * a105;
  a55 = a55 + a91;
  a91 = a90 * a2;
  a55 = a55 + a91;
  a90 = a90 * a70;
  a55 = a55 - a90;
  a90 = a89 * a105;
  a55 = a55 + a90;
  a90 = a89 * a2;
  a55 = a55 + a90;
  a89 = a89 * a70;
  a55 = a55 - a89;
  a105 = a93 * a105;
  a55 = a55 + a105;
  a2 = a93 * a2;
  a55 = a55 + a2;
  a93 = a93 * a70;
  a55 = a55 - a93;
  a94 = a94 * a42;
  a113 = a113 * a65;
  a94 = a94 + a113;
  a94 = a48 * a94;
  a55 = a55 + a94;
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
  a61 = a61 * a109;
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
  a68 = a68 * a77;
  a47 = a47 - a68;
  a67 = a67 * a108;
  a47 = a47 - a67;
  a22 = a22 * a69;
  a47 = a47 - a22;
  a25 = a25 + a47;
  a47 = a48 * a50;
  a129 = a129 * a47;
  a22 = a155 * a47;
  a129 = a129 + a22;
  a22 = a48 * a128;
  a69 = a155 * a22;
  a129 = a129 + a69;
  a155 = a155 * a133;
  a129 = a129 - a155;
  a138 = a145 * a138;
  a129 = a129 + a138;
  a145 = a145 * a135;
  a129 = a129 + a145;
  a148 = a148 * a47;
  a129 = a129 + a148;
  a147 = a147 * a47;
  a129 = a129 + a147;
  a139 = a139 * a47;
  a129 = a129 + a139;
  a150 = a150 * a47;
  a129 = a129 + a150;
  a49 = a49 * a47;
  a129 = a129 + a49;
  a151 = a151 * a47;
  a129 = a129 + a151;
  a136 = a136 * a146;
  a129 = a129 - a136;
  a34 = a34 * a133;
  a129 = a129 + a34;
  a137 = a137 * a146;
  a129 = a129 + a137;
  a152 = a152 * a133;
  a129 = a129 - a152;
  a153 = a153 * a133;
  a129 = a129 - a153;
  a154 = a154 * a133;
  a129 = a129 - a154;
  a154 = a157 * a47;
  a129 = a129 + a154;
  a154 = a157 * a22;
  a129 = a129 + a154;
  a157 = a157 * a133;
  a129 = a129 - a157;
  a157 = a156 * a47;
  a129 = a129 + a157;
  a157 = a156 * a22;
  a129 = a129 + a157;
  a156 = a156 * a133;
  a129 = a129 - a156;
  a156 = a126 * a47;
  a129 = a129 + a156;
  a156 = a126 * a22;
  a129 = a129 + a156;
  a126 = a126 * a133;
  a129 = a129 - a126;
  a47 = a159 * a47;
  a129 = a129 + a47;
  a22 = a159 * a22;
  a129 = a129 + a22;
  a159 = a159 * a133;
  a129 = a129 - a159;
  a160 = a160 * a50;
  a165 = a165 * a128;
  a160 = a160 + a165;
  a48 = a48 * a160;
  a129 = a129 + a48;
  a25 = a25 + a129;
  a117 = a117 * a54;
  a117 = a117 * a120;
  a117 = a117 * a37;
  a36 = a36 * a121;
  a36 = a36 * a54;
  a36 = a36 * a120;
  a118 = a118 * a122;
  a36 = a36 + a118;
  a143 = a124 * a143;
  a36 = a36 + a143;
  a124 = a124 * a144;
  a36 = a36 + a124;
  a117 = a117 - a36;
  a125 = a125 * a54;
  a125 = a125 * a127;
  a125 = a125 * a131;
  a117 = a117 + a125;
  a54 = a29 * a54;
  a125 = a120 * a54;
  a117 = a117 - a125;
  a58 = a32 * a58;
  a120 = a120 * a58;
  a117 = a117 - a120;
  a54 = a127 * a54;
  a117 = a117 - a54;
  a127 = a127 * a58;
  a117 = a117 - a127;
  a37 = a37 * a123;
  a117 = a117 - a37;
  a131 = a131 * a140;
  a117 = a117 - a131;
  a130 = a130 * a142;
  a117 = a117 - a130;
  a24 = a24 * a132;
  a117 = a117 - a24;
  a25 = a25 + a117;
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
  a96 = cd_vfmax(a96, a10);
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
  a96 = cd_vfmax(a96, a29);
  res[0][20] = a96;
  res[0][21] = a9;
  res[0][22] = a8;
  res[0][23] = a28;
  res[0][24] = a27;
  res[0][25] = a102;
  res[0][26] = a103;
  res[0][27] = a101;
  res[0][28] = a4;
  res[0][29] = a100;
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
#define two_arm_bar_RR_NP 46

static const int two_arm_bar_RR_rigid[2] = {1, 1};
static const int two_arm_bar_RR_arm_of[4] = {0, 0, 1, 1};     /* arm of each joint */
static const int two_arm_bar_RR_wrench_of[2] = {0, 2};  /* offset of each arm's grasp wrench */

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
  enum { NA = 2, NQ = 7, NL = 1, NJ = 4, NF = 4 };
  const casadi_real *mq = row0, *mf = row0 + 2 * NQ, *mt = mf + NF, *mres = mt + NL + 1;
  const casadi_real *mee = mres + 1, *mfc = mee + 2 * NA, *mpen = mfc + 4;
  const casadi_real *pose_des = row0 + 30, *ee_des = pose_des + 9, *t_des = ee_des + 2 * NA;
  const casadi_real *tau = t_des + 2 * NL + NJ, *mqd = row0 + NQ, *vel_des = pose_des + 3, energy = mt[NL];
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
    const casadi_real* fi = mf + two_arm_bar_RR_wrench_of[i];
    casadi_real e = sqrt(dx * dx + dy * dy), g = sqrt(fi[0] * fi[0] + fi[1] * fi[1]);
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
  for (i = 0; i < NJ; ++i) {
    if (fabs(tau[i]) > a->tau_max) a->tau_max = fabs(tau[i]);
    if (fabs(tau[i]) > a->tau_arm[two_arm_bar_RR_arm_of[i]]) a->tau_arm[two_arm_bar_RR_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_bar_RR_acc_finish(const two_arm_bar_RR_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 1, NJ = 4 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
  metrics[0] = a->pe_max; metrics[1] = a->n ? sqrt(a->pe_sq / a->n) : NAN; metrics[2] = deg * a->phi_max;
  metrics[3] = a->late ? a->y_late / a->late : NAN; metrics[4] = a->late ? deg * a->phi_late / a->late : NAN;
  metrics[5] = a->ee_max; metrics[6] = a->n ? sqrt(a->ee_sq / (a->n * NA)) : NAN;
  metrics[7] = a->fc_max; metrics[8] = a->late ? a->fc_late / a->late : NAN; metrics[9] = a->t_on;
  metrics[10] = a->after ? a->ie_max : 0.0; metrics[11] = a->after ? sqrt(a->ie_sq / (a->after * NL)) : 0.0;
  metrics[12] = a->ie_t; metrics[13] = a->ieq_max; metrics[14] = a->infl_n ? a->infl : NAN; metrics[15] = a->fg_max;
  metrics[16] = a->tau_max; metrics[17] = st; metrics[18] = a->res_max;
  metrics[19] = a->late ? a->v_late : NAN; metrics[20] = a->late ? deg * a->w_late : NAN;
  metrics[21] = a->n ? a->e_max : NAN; metrics[22] = a->e_last; metrics[23] = a->n ? deg * sqrt(a->phi_sq / a->n) : NAN;
  for (i = 0; i < NA; ++i) metrics[24 + i] = a->tau_arm[i], metrics[24 + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[24 + NA + two_arm_bar_RR_arm_of[i]]) metrics[24 + NA + two_arm_bar_RR_arm_of[i]] = sat_time[i];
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
  enum { W = CD_LANES, NA = 2, NJ = 4, NF = 4, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 46, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ], tau_cmd[NJ];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[NF], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[NJ][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < NJ; ++i) {
        qref[i][l] = qref0[m * NJ + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * NJ + i] = 0;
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
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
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
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_mic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < NJ; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < NJ; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * NJ + i];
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
          for (i = 0; i < NJ; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = tau[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = sat[i][l];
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
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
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
  enum { W = CD_LANES, NA = 2, NJ = 4, NF = 4, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 46, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ], tau_cmd[NJ];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[NF], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[NJ][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < NJ; ++i) {
        qref[i][l] = qref0[m * NJ + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * NJ + i] = 0;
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
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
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
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_aoc_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < NJ; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < NJ; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * NJ + i];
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
          for (i = 0; i < NJ; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = tau[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = sat[i][l];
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
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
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
  enum { W = CD_LANES, NA = 2, NJ = 4, NF = 4, NQ = 7, NY = 2 * 3, NL = 1, NREC = 57, NPLANT = 30,
         NP = 46, NCP = 11, NPP = 7, NWP = 8, NMET = 28 };
  long long m0, n_failed = 0;
  for (m0 = 0; m0 < n_mem; m0 += W) {
    cdv y[NY], y_new[NY], qref[NJ], q[NQ], qd[NQ], s2[NA], tau[NJ], tau_cmd[NJ];
    cdv wall_f[2], wall_w[3], wall_p[2], wall_d[1], f_meas[NF];
    cdv t_int[NL], t_cmd[NL], t_des[NL], t_meas[NL], t_err[NL], F_cmd[NF], pose_des[3];
    cdv ee_des[2 * NA], path_x[3], path_v[3], path_a[3], row[NPLANT];
    cdv P[NP], CP[NCP], PP[NPP], WP[NWP], WX[3], tv, dtv = cd_splat(dt);
    casadi_real sat[NJ][W], t_ctrl = dt * (casadi_real)n_sub, rowbuf[NREC];
    long long mem[W], r[W], k = 0, any_meas = 0;
    int active[W], n_active = 0, l, i, rec_now, met_now;
    two_arm_bar_RR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RR_acc_init(&acc[l]);
      for (i = 0; i < NY; ++i) y[i][l] = y0[m * NY + i];
      for (i = 0; i < NJ; ++i) {
        qref[i][l] = qref0[m * NJ + i]; tau[i][l] = 0; tau_cmd[i][l] = 0; sat[i][l] = 0;
        if (active[l]) sat_time[m * NJ + i] = 0;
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
      if (metrics) two_arm_bar_RR_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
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
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RR_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        { const cdv* a[9] = {&tv, q, qd, wall_w, f_meas, t_int, P, CP, PP};
          cdv* o[8] = {tau_cmd, t_cmd, t_des, t_meas, t_err, F_cmd, pose_des, ee_des};
          two_arm_bar_oic_v(a, o); }
        { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {path_x, path_v, path_a}; two_arm_bar_path_v(a, o); }
        for (l = 0; l < W; ++l) {
          long long m = mem[l];
          int bad_cmd = 0, any_sat = 0;
          if (!active[l]) continue;
          for (i = 0; i < NJ; ++i) if (!isfinite(tau_cmd[i][l])) bad_cmd = 1;  /* before clipping hides it */
          if (bad_cmd) { two_arm_bar_RR_FINISH(l, 1, -1); continue; }
          for (i = 0; i < NJ; ++i) {
            casadi_real c = tau_cmd[i][l], tm = tau_max[m * NJ + i];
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
          for (i = 0; i < NJ; ++i) *rw++ = tau_cmd[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = tau[i][l];
          for (i = 0; i < NJ; ++i) *rw++ = sat[i][l];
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
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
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
 * NP = 46 plant parameters and NWP = 8 wall parameters.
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
  out[5] = 4; out[6] = 46; out[7] = 8; out[8] = 31; out[9] = 30;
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
  enum { W = CD_LANES, NY = 6, NR = 4, NQ = 7, NS = 2, NP = 46 };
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
  enum { W = CD_LANES, NY = 6, NR = 4, NQ = 7, NS = 2, NT = 4, NP = 46,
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
  enum { W = CD_LANES, NY = 6, NR = 4, NT = 4, NP = 46, NWP = 8, NROW = 30 };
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
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 46, NWP = 8, NL = 1,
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
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 46, NWP = 8, NL = 1,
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
  enum { W = CD_LANES, NY = 6, NQ = 7, NT = 4, NP = 46, NWP = 8, NL = 1,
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
