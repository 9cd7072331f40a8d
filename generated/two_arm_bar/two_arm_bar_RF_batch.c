/* coopdyn generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps RF.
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

static void two_arm_bar_RF_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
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
  a7 = a7 * a5;
  a4 = a4 * a8;
  a7 = a7 + a4;
  a4 = a11 + a7;
  a8 = arg[2][1];
  a4 = a4 - a8;
  a8 = a4 * a4;
  a10 = a10 + a8;
  a8 = a0 * a0;
  a8 = a10 - a8;
  a5 = a1 * a1;
  a8 = a8 - a5;
  a5 = cd_splat(2.0) * a0;
  a5 = a5 * a1;
  a8 = a8 / a5;
  a5 = a1 * a8;
  a5 = a0 + a5;
  a12 = a5 * a4;
  a13 = arg[2][16];
  a14 = cd_splat(1.0);
  a15 = a8 * a8;
  a14 = a14 - a15;
  a14 = cd_vsqrt(a14);
  a13 = a13 * a14;
  a1 = a1 * a13;
  a14 = a1 * a9;
  a12 = a12 - a14;
  a12 = a12 / a10;
  a5 = a5 * a9;
  a1 = a1 * a4;
  a5 = a5 + a1;
  a5 = a5 / a10;
  a10 = cd_vatan2(a12, a5);
  a1 = cd_splat(6.283185307179586);
  a14 = arg[1][0];
  a14 = a10 - a14;
  a15 = cd_splat(3.141592653589793);
  a14 = a14 + a15;
  a14 = a14 / a1;
  a14 = cd_vfloor(a14);
  a14 = a1 * a14;
  a10 = a10 - a14;
  res[0][0] = a10;
  a8 = cd_vatan2(a13, a8);
  a10 = arg[1][1];
  a10 = a8 - a10;
  a10 = a10 + a15;
  a10 = a10 / a1;
  a10 = cd_vfloor(a10);
  a1 = a1 * a10;
  a8 = a8 - a1;
  res[0][1] = a8;
  a8 = arg[0][3];
  res[0][2] = a8;
  a8 = arg[0][4];
  res[0][3] = a8;
  res[0][4] = a2;
  res[0][5] = a11;
  res[0][6] = a3;
  a5 = a0 * a5;
  a5 = a9 - a5;
  a0 = a0 * a12;
  a0 = a4 - a0;
  a12 = a0 * a9;
  a3 = a4 * a5;
  a12 = a12 - a3;
  a5 = a5 / a12;
  a3 = arg[0][5];
  a11 = arg[0][7];
  a7 = a11 * a7;
  a7 = a3 - a7;
  a5 = a5 * a7;
  a0 = a0 / a12;
  a2 = arg[0][6];
  a6 = a11 * a6;
  a6 = a2 + a6;
  a0 = a0 * a6;
  a5 = a5 + a0;
  res[1][0] = a5;
  a9 = a9 / a12;
  a9 = a9 * a7;
  a4 = a4 / a12;
  a4 = a4 * a6;
  a9 = a9 + a4;
  a9 = -a9;
  res[1][1] = a9;
  a9 = arg[0][8];
  res[1][2] = a9;
  a9 = arg[0][9];
  res[1][3] = a9;
  res[1][4] = a3;
  res[1][5] = a2;
  res[1][6] = a11;
  res[2][0] = a13;
  a8 = cd_vsin(a8);
  res[2][1] = a8;
}
static void two_arm_bar_RF_cstep_v(const cdv* const* arg, cdv* const* res)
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
  cdv a160, a161, a162, a163, a164, a165, a166, a167, a168, a169, a170, a171, a172, a173, a174;
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][5];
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
  a23 = arg[0][7];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][6];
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
  a87 = a87 * a38;
  a63 = a63 - a87;
  a87 = a70 * a63;
  a49 = a49 + a87;
  a81 = a81 - a49;
  a26 = a26 + a81;
  a49 = arg[3][31];
  a87 = arg[3][17];
  a42 = arg[0][3];
  a66 = cd_vcos(a42);
  a64 = arg[3][19];
  a86 = a66 * a64;
  a78 = arg[0][4];
  a59 = a42 + a78;
  a91 = cd_vcos(a59);
  a92 = arg[3][20];
  a93 = a91 * a92;
  a94 = a86 + a93;
  a95 = a87 + a94;
  a96 = arg[3][29];
  a97 = a9 * a96;
  a98 = arg[3][30];
  a99 = a12 * a98;
  a97 = a97 - a99;
  a99 = a0 + a97;
  a95 = a95 - a99;
  a95 = a49 * a95;
  a99 = arg[3][32];
  a100 = cd_vsin(a42);
  a101 = a64 * a100;
  a59 = cd_vsin(a59);
  a102 = a92 * a59;
  a103 = a101 + a102;
  a104 = arg[0][8];
  a105 = a103 * a104;
  a106 = arg[0][9];
  a107 = a102 * a106;
  a105 = a105 + a107;
  a12 = a12 * a96;
  a9 = a9 * a98;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a105 = a105 + a9;
  a105 = a99 * a105;
  a95 = a95 - a105;
  a26 = a26 + a95;
  a105 = a27 + a37;
  a9 = a26 / a105;
  a89 = a65 * a89;
  a107 = a39 * a73;
  a89 = a89 - a107;
  a51 = a89 * a51;
  a73 = a65 * a73;
  a45 = a39 * a45;
  a73 = a73 - a45;
  a33 = a73 * a33;
  a51 = a51 - a33;
  a33 = a51 / a105;
  a45 = arg[2][1];
  a14 = a14 * a16;
  a107 = cd_vif0(a19, a14);
  a107 = a45 + a107;
  a108 = a27 * a57;
  a107 = a107 + a108;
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
  a107 = a107 + a54;
  a76 = arg[3][18];
  a63 = a76 + a103;
  a73 = a17 + a12;
  a63 = a63 - a73;
  a63 = a49 * a63;
  a73 = a94 * a104;
  a39 = a93 * a106;
  a73 = a73 + a39;
  a39 = a23 * a97;
  a39 = a25 + a39;
  a73 = a73 - a39;
  a73 = a99 * a73;
  a63 = a63 + a73;
  a107 = a107 + a63;
  a73 = a33 * a26;
  a107 = a107 - a73;
  a73 = a27 + a89;
  a39 = a33 * a33;
  a39 = a39 * a105;
  a73 = a73 - a39;
  a39 = a107 / a73;
  a89 = a31 * a89;
  a70 = a38 * a70;
  a89 = a89 - a70;
  a51 = a31 * a51;
  a37 = a38 * a37;
  a51 = a51 - a37;
  a37 = a51 / a105;
  a70 = a37 * a33;
  a70 = a70 * a105;
  a70 = a89 - a70;
  a70 = a70 / a73;
  a65 = arg[2][2];
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a19 = cd_vif0(a19, a18);
  a11 = a11 - a19;
  a11 = a65 + a11;
  a54 = a31 * a54;
  a81 = a38 * a81;
  a54 = a54 - a81;
  a11 = a11 + a54;
  a97 = a97 * a63;
  a12 = a12 * a95;
  a97 = a97 - a12;
  a11 = a11 + a97;
  a26 = a37 * a26;
  a107 = a70 * a107;
  a26 = a26 + a107;
  a11 = a11 - a26;
  a26 = arg[3][35];
  a89 = a89 * a31;
  a51 = a51 * a38;
  a89 = a89 - a51;
  a89 = a26 + a89;
  a51 = a37 * a37;
  a51 = a51 * a105;
  a105 = a70 * a70;
  a105 = a105 * a73;
  a51 = a51 + a105;
  a89 = a89 - a51;
  a11 = a11 / a89;
  a70 = a70 * a11;
  a39 = a39 - a70;
  a33 = a33 * a39;
  a37 = a37 * a11;
  a33 = a33 + a37;
  a9 = a9 - a33;
  a33 = a4 * a9;
  a33 = a3 + a33;
  a37 = cd_splat(2.0) * a33;
  a37 = a3 + a37;
  a70 = a4 * a3;
  a70 = a0 + a70;
  a89 = a4 * a23;
  a89 = a8 + a89;
  a51 = cd_vcos(a89);
  a105 = a51 * a10;
  a89 = cd_vsin(a89);
  a73 = a89 * a13;
  a105 = a105 - a73;
  a73 = a70 + a105;
  a73 = a73 - a15;
  a73 = a7 * a73;
  a38 = a4 * a25;
  a38 = a17 + a38;
  a31 = a89 * a10;
  a107 = a51 * a13;
  a31 = a31 + a107;
  a107 = a38 + a31;
  a107 = a107 - a20;
  a107 = a16 * a107;
  a73 = a73 + a107;
  a107 = -a73;
  a107 = cd_b2d(a6 < a107);
  a73 = a21 * a73;
  a97 = a4 * a11;
  a97 = a23 + a97;
  a12 = a97 * a31;
  a12 = a33 - a12;
  a12 = a7 * a12;
  a54 = a4 * a39;
  a54 = a25 + a54;
  a81 = a97 * a105;
  a81 = a54 + a81;
  a81 = a16 * a81;
  a12 = a12 + a81;
  a12 = a22 * a12;
  a73 = a73 + a12;
  a73 = -a73;
  a73 = cd_vfmax(a6, a73);
  a12 = a73 * a7;
  a81 = cd_vif0(a107, a12);
  a81 = a5 + a81;
  a81 = a81 + a29;
  a19 = a51 * a30;
  a18 = a89 * a32;
  a19 = a19 - a18;
  a18 = a70 + a19;
  a18 = a18 - a34;
  a24 = a18 * a18;
  a14 = a89 * a30;
  a50 = a51 * a32;
  a14 = a14 + a50;
  a50 = a38 + a14;
  a50 = a50 - a40;
  a109 = a50 * a50;
  a24 = a24 + a109;
  a109 = a24 - a41;
  a109 = a109 - a43;
  a109 = a109 / a44;
  a110 = a36 * a109;
  a110 = a35 + a110;
  a111 = a110 * a18;
  a109 = a109 * a109;
  a109 = a48 - a109;
  a109 = cd_vsqrt(a109);
  a109 = a47 * a109;
  a109 = a36 * a109;
  a112 = a109 * a50;
  a111 = a111 + a112;
  a111 = a111 / a24;
  a112 = a35 * a111;
  a112 = a18 - a112;
  a110 = a110 * a50;
  a109 = a109 * a18;
  a110 = a110 - a109;
  a110 = a110 / a24;
  a24 = a35 * a110;
  a109 = a50 - a24;
  a113 = a109 * a18;
  a114 = a50 * a112;
  a113 = a113 - a114;
  a114 = a112 / a113;
  a115 = a111 * a53;
  a115 = a115 * a28;
  a115 = a115 * a55;
  a116 = a111 * a58;
  a115 = a115 - a116;
  a116 = a112 / a36;
  a117 = cd_splat(2.0) * a116;
  a117 = a117 * a61;
  a117 = a117 * a35;
  a117 = a117 * a62;
  a117 = a117 * a110;
  a118 = a97 * a14;
  a118 = a33 - a118;
  a119 = a114 * a118;
  a120 = a109 / a113;
  a121 = a97 * a19;
  a121 = a54 + a121;
  a122 = a120 * a121;
  a119 = a119 + a122;
  a117 = a117 * a119;
  a18 = a18 / a113;
  a118 = a18 * a118;
  a50 = a50 / a113;
  a121 = a50 * a121;
  a118 = a118 + a121;
  a117 = a117 * a118;
  a115 = a115 - a117;
  a117 = a116 * a61;
  a117 = a117 * a35;
  a117 = a117 * a62;
  a117 = a117 * a110;
  a121 = a118 * a118;
  a117 = a117 * a121;
  a115 = a115 + a117;
  a117 = a116 * a60;
  a113 = a117 * a28;
  a113 = a113 * a62;
  a115 = a115 + a113;
  a113 = a67 * a110;
  a115 = a115 + a113;
  a113 = a68 * a110;
  a115 = a115 + a113;
  a113 = a109 / a36;
  a122 = a69 * a113;
  a115 = a115 + a122;
  a122 = a71 * a113;
  a115 = a115 + a122;
  a122 = a72 * a110;
  a115 = a115 + a122;
  a122 = a111 * a35;
  a123 = a122 * a74;
  a115 = a115 - a123;
  a118 = a119 * a118;
  a118 = -a118;
  a118 = cd_splat(2.0) * a118;
  a123 = a62 * a113;
  a124 = a60 * a123;
  a125 = a118 * a124;
  a125 = a125 * a24;
  a115 = a115 - a125;
  a125 = a124 * a24;
  a125 = a125 * a121;
  a115 = a115 - a125;
  a125 = a116 * a62;
  a126 = a60 * a125;
  a127 = a122 * a121;
  a128 = a126 * a127;
  a115 = a115 - a128;
  a128 = a122 * a118;
  a129 = a126 * a128;
  a115 = a115 - a129;
  a123 = a61 * a123;
  a127 = a123 * a127;
  a115 = a115 - a127;
  a128 = a123 * a128;
  a115 = a115 - a128;
  a128 = a116 * a80;
  a115 = a115 - a128;
  a115 = a52 - a115;
  a127 = a114 * a115;
  a117 = a117 * a83;
  a129 = a113 * a84;
  a117 = a117 + a129;
  a129 = a113 * a85;
  a117 = a117 + a129;
  a119 = a119 * a119;
  a129 = a24 * a119;
  a130 = a129 * a124;
  a117 = a117 + a130;
  a125 = a61 * a125;
  a130 = a129 * a125;
  a117 = a117 - a130;
  a130 = a122 * a119;
  a131 = a126 * a130;
  a117 = a117 + a131;
  a131 = a123 * a130;
  a117 = a117 + a131;
  a117 = a117 - a128;
  a117 = a82 - a117;
  a128 = a18 * a117;
  a127 = a127 - a128;
  a111 = a111 * a111;
  a128 = a55 * a111;
  a131 = a56 * a128;
  a131 = a79 + a131;
  a128 = a128 * a90;
  a131 = a131 + a128;
  a110 = a110 * a110;
  a128 = a55 * a110;
  a132 = a56 * a128;
  a131 = a131 + a132;
  a128 = a90 * a128;
  a131 = a131 + a128;
  a111 = a111 * a88;
  a131 = a131 + a111;
  a110 = a110 * a88;
  a131 = a131 + a110;
  a124 = a122 * a124;
  a110 = cd_splat(2.0) * a124;
  a131 = a131 - a110;
  a122 = a122 * a125;
  a125 = cd_splat(2.0) * a122;
  a131 = a131 + a125;
  a126 = a24 * a126;
  a125 = cd_splat(2.0) * a126;
  a131 = a131 + a125;
  a24 = a24 * a123;
  a123 = cd_splat(2.0) * a24;
  a131 = a131 + a123;
  a116 = a116 * a116;
  a116 = a116 * a62;
  a123 = a77 * a116;
  a123 = a75 + a123;
  a116 = a116 * a46;
  a123 = a123 + a116;
  a113 = a113 * a113;
  a113 = a62 * a113;
  a116 = a77 * a113;
  a123 = a123 + a116;
  a113 = a46 * a113;
  a123 = a123 + a113;
  a131 = a131 + a123;
  a113 = a114 * a131;
  a122 = a122 - a124;
  a122 = a122 + a126;
  a122 = a122 + a24;
  a122 = a122 + a123;
  a24 = a18 * a122;
  a113 = a113 - a24;
  a24 = a113 * a114;
  a126 = a114 * a122;
  a124 = a18 * a123;
  a126 = a126 - a124;
  a124 = a126 * a18;
  a24 = a24 - a124;
  a124 = a112 * a118;
  a116 = a112 * a119;
  a124 = a124 + a116;
  a112 = a112 * a121;
  a124 = a124 + a112;
  a124 = a124 + a130;
  a130 = a97 * a97;
  a112 = a130 * a19;
  a124 = a124 - a112;
  a112 = a24 * a124;
  a113 = a113 * a120;
  a126 = a126 * a50;
  a113 = a113 - a126;
  a118 = a118 * a109;
  a118 = a118 + a129;
  a119 = a109 * a119;
  a118 = a118 + a119;
  a109 = a109 * a121;
  a118 = a118 + a109;
  a130 = a130 * a14;
  a118 = a118 - a130;
  a130 = a113 * a118;
  a112 = a112 + a130;
  a127 = a127 - a112;
  a81 = a81 + a127;
  a112 = a4 * a104;
  a112 = a42 + a112;
  a130 = cd_vcos(a112);
  a109 = a130 * a64;
  a121 = a4 * a106;
  a121 = a78 + a121;
  a121 = a112 + a121;
  a119 = cd_vcos(a121);
  a129 = a119 * a92;
  a126 = a109 + a129;
  a116 = a87 + a126;
  a125 = a51 * a96;
  a110 = a89 * a98;
  a125 = a125 - a110;
  a70 = a70 + a125;
  a116 = a116 - a70;
  a116 = a49 * a116;
  a112 = cd_vsin(a112);
  a70 = a64 * a112;
  a121 = cd_vsin(a121);
  a110 = a92 * a121;
  a111 = a70 + a110;
  a128 = arg[3][24];
  a132 = arg[3][27];
  a133 = a132 * a132;
  a134 = a91 * a91;
  a135 = arg[3][22];
  a134 = a134 * a135;
  a136 = a133 * a134;
  a136 = a128 + a136;
  a137 = arg[3][28];
  a138 = a137 * a137;
  a134 = a134 * a138;
  a136 = a136 + a134;
  a134 = a59 * a59;
  a134 = a135 * a134;
  a139 = a133 * a134;
  a136 = a136 + a139;
  a134 = a138 * a134;
  a136 = a136 + a134;
  a134 = arg[3][23];
  a139 = arg[3][25];
  a140 = a139 * a139;
  a141 = arg[3][21];
  a142 = a66 * a66;
  a143 = a141 * a142;
  a144 = a140 * a143;
  a144 = a134 + a144;
  a145 = arg[3][26];
  a146 = a145 * a145;
  a143 = a143 * a146;
  a144 = a144 + a143;
  a143 = a100 * a100;
  a147 = a141 * a143;
  a148 = a140 * a147;
  a144 = a144 + a148;
  a147 = a146 * a147;
  a144 = a144 + a147;
  a147 = a64 * a64;
  a147 = a147 * a135;
  a142 = a142 * a147;
  a144 = a144 + a142;
  a143 = a143 * a147;
  a144 = a144 + a143;
  a143 = a135 * a59;
  a142 = a137 * a143;
  a148 = a86 * a142;
  a149 = cd_splat(2.0) * a148;
  a144 = a144 - a149;
  a149 = a91 * a135;
  a150 = a132 * a149;
  a151 = a86 * a150;
  a152 = cd_splat(2.0) * a151;
  a144 = a144 + a152;
  a149 = a137 * a149;
  a152 = a101 * a149;
  a153 = cd_splat(2.0) * a152;
  a144 = a144 + a153;
  a143 = a132 * a143;
  a153 = a101 * a143;
  a154 = cd_splat(2.0) * a153;
  a144 = a144 + a154;
  a144 = a144 + a136;
  a154 = a144 * a136;
  a151 = a151 - a148;
  a151 = a151 + a152;
  a151 = a151 + a153;
  a151 = a151 + a136;
  a153 = a151 * a151;
  a154 = a154 - a153;
  a136 = a136 / a154;
  a153 = arg[1][2];
  a152 = a66 * a145;
  a152 = a152 * a28;
  a152 = a152 * a141;
  a148 = a57 * a141;
  a148 = a139 * a148;
  a66 = a66 * a148;
  a152 = a152 - a66;
  a66 = cd_splat(2.0) * a91;
  a66 = a66 * a132;
  a66 = a66 * a64;
  a66 = a66 * a135;
  a66 = a66 * a100;
  a66 = a66 * a104;
  a66 = a66 * a106;
  a152 = a152 + a66;
  a66 = a91 * a132;
  a66 = a66 * a64;
  a66 = a66 * a135;
  a66 = a66 * a100;
  a155 = a106 * a106;
  a66 = a66 * a155;
  a152 = a152 + a66;
  a66 = a91 * a137;
  a156 = a66 * a28;
  a156 = a156 * a135;
  a152 = a152 + a156;
  a139 = a139 * a28;
  a139 = a139 * a141;
  a156 = a139 * a100;
  a152 = a152 + a156;
  a156 = a145 * a57;
  a156 = a156 * a141;
  a157 = a156 * a100;
  a152 = a152 + a157;
  a157 = a132 * a28;
  a157 = a157 * a135;
  a158 = a157 * a59;
  a152 = a152 + a158;
  a158 = a137 * a57;
  a158 = a158 * a135;
  a159 = a158 * a59;
  a152 = a152 + a159;
  a159 = a28 * a64;
  a159 = a159 * a135;
  a100 = a159 * a100;
  a152 = a152 + a100;
  a57 = a57 * a135;
  a100 = a86 * a57;
  a152 = a152 - a100;
  a100 = a104 * a106;
  a100 = cd_splat(2.0) * a100;
  a160 = a100 * a142;
  a160 = a160 * a101;
  a152 = a152 - a160;
  a160 = a142 * a101;
  a160 = a160 * a155;
  a152 = a152 - a160;
  a155 = a86 * a155;
  a160 = a149 * a155;
  a152 = a152 - a160;
  a100 = a86 * a100;
  a160 = a149 * a100;
  a152 = a152 - a160;
  a155 = a143 * a155;
  a152 = a152 - a155;
  a100 = a143 * a100;
  a152 = a152 - a100;
  a100 = a132 * a57;
  a91 = a91 * a100;
  a152 = a152 - a91;
  a152 = a153 - a152;
  a94 = a94 * a63;
  a103 = a103 * a95;
  a94 = a94 - a103;
  a152 = a152 - a94;
  a136 = a136 * a152;
  a151 = a151 / a154;
  a94 = arg[1][3];
  a103 = a28 * a135;
  a66 = a66 * a103;
  a155 = a132 * a103;
  a160 = a59 * a155;
  a66 = a66 + a160;
  a160 = a137 * a57;
  a59 = a59 * a160;
  a66 = a66 + a59;
  a59 = a104 * a104;
  a101 = a101 * a59;
  a142 = a101 * a142;
  a66 = a66 + a142;
  a101 = a101 * a150;
  a66 = a66 - a101;
  a86 = a86 * a59;
  a149 = a149 * a86;
  a66 = a66 + a149;
  a143 = a143 * a86;
  a66 = a66 + a143;
  a66 = a66 - a91;
  a66 = a94 - a66;
  a93 = a93 * a63;
  a102 = a102 * a95;
  a93 = a93 - a102;
  a66 = a66 - a93;
  a93 = a151 * a66;
  a136 = a136 - a93;
  a93 = a4 * a136;
  a93 = a104 + a93;
  a102 = a111 * a93;
  a144 = a144 / a154;
  a144 = a144 * a66;
  a151 = a151 * a152;
  a144 = a144 - a151;
  a151 = a4 * a144;
  a151 = a106 + a151;
  a152 = a110 * a151;
  a102 = a102 + a152;
  a89 = a89 * a96;
  a51 = a51 * a98;
  a89 = a89 + a51;
  a51 = a97 * a89;
  a51 = a33 - a51;
  a102 = a102 + a51;
  a102 = a99 * a102;
  a116 = a116 - a102;
  a81 = a81 + a116;
  a102 = a27 + a24;
  a51 = a81 / a102;
  a131 = a120 * a131;
  a152 = a50 * a122;
  a131 = a131 - a152;
  a114 = a131 * a114;
  a122 = a120 * a122;
  a123 = a50 * a123;
  a122 = a122 - a123;
  a18 = a122 * a18;
  a114 = a114 - a18;
  a18 = a114 / a102;
  a73 = a73 * a16;
  a123 = cd_vif0(a107, a73);
  a123 = a45 + a123;
  a123 = a123 + a108;
  a115 = a120 * a115;
  a117 = a50 * a117;
  a115 = a115 - a117;
  a124 = a114 * a124;
  a131 = a131 * a120;
  a122 = a122 * a50;
  a131 = a131 - a122;
  a118 = a131 * a118;
  a124 = a124 + a118;
  a115 = a115 - a124;
  a123 = a123 + a115;
  a124 = a76 + a111;
  a38 = a38 + a89;
  a124 = a124 - a38;
  a124 = a49 * a124;
  a38 = a126 * a93;
  a118 = a129 * a151;
  a38 = a38 + a118;
  a118 = a97 * a125;
  a118 = a54 + a118;
  a38 = a38 - a118;
  a38 = a99 * a38;
  a124 = a124 + a38;
  a123 = a123 + a124;
  a38 = a18 * a81;
  a123 = a123 - a38;
  a38 = a27 + a131;
  a118 = a18 * a18;
  a118 = a118 * a102;
  a38 = a38 - a118;
  a118 = a123 / a38;
  a131 = a19 * a131;
  a113 = a14 * a113;
  a131 = a131 - a113;
  a114 = a19 * a114;
  a24 = a14 * a24;
  a114 = a114 - a24;
  a24 = a114 / a102;
  a113 = a24 * a18;
  a113 = a113 * a102;
  a113 = a131 - a113;
  a113 = a113 / a38;
  a105 = a105 * a73;
  a105 = cd_vif0(a107, a105);
  a31 = a31 * a12;
  a107 = cd_vif0(a107, a31);
  a105 = a105 - a107;
  a105 = a65 + a105;
  a115 = a19 * a115;
  a127 = a14 * a127;
  a115 = a115 - a127;
  a105 = a105 + a115;
  a125 = a125 * a124;
  a89 = a89 * a116;
  a125 = a125 - a89;
  a105 = a105 + a125;
  a81 = a24 * a81;
  a123 = a113 * a123;
  a81 = a81 + a123;
  a105 = a105 - a81;
  a131 = a131 * a19;
  a114 = a114 * a14;
  a131 = a131 - a114;
  a131 = a26 + a131;
  a114 = a24 * a24;
  a114 = a114 * a102;
  a102 = a113 * a113;
  a102 = a102 * a38;
  a114 = a114 + a102;
  a131 = a131 - a114;
  a105 = a105 / a131;
  a113 = a113 * a105;
  a118 = a118 - a113;
  a18 = a18 * a118;
  a24 = a24 * a105;
  a18 = a18 + a24;
  a51 = a51 - a18;
  a18 = a4 * a51;
  a18 = a3 + a18;
  a24 = cd_splat(2.0) * a18;
  a37 = a37 + a24;
  a33 = a4 * a33;
  a33 = a0 + a33;
  a24 = a4 * a97;
  a24 = a8 + a24;
  a113 = cd_vcos(a24);
  a131 = a113 * a10;
  a24 = cd_vsin(a24);
  a114 = a24 * a13;
  a131 = a131 - a114;
  a114 = a33 + a131;
  a114 = a114 - a15;
  a114 = a7 * a114;
  a102 = a4 * a54;
  a102 = a17 + a102;
  a38 = a24 * a10;
  a14 = a113 * a13;
  a38 = a38 + a14;
  a14 = a102 + a38;
  a14 = a14 - a20;
  a14 = a16 * a14;
  a114 = a114 + a14;
  a14 = -a114;
  a14 = cd_b2d(a6 < a14);
  a114 = a21 * a114;
  a19 = a4 * a105;
  a19 = a23 + a19;
  a81 = a19 * a38;
  a81 = a18 - a81;
  a81 = a7 * a81;
  a123 = a4 * a118;
  a123 = a25 + a123;
  a125 = a19 * a131;
  a125 = a123 + a125;
  a125 = a16 * a125;
  a81 = a81 + a125;
  a81 = a22 * a81;
  a114 = a114 + a81;
  a114 = -a114;
  a114 = cd_vfmax(a6, a114);
  a81 = a114 * a7;
  a125 = cd_vif0(a14, a81);
  a125 = a5 + a125;
  a125 = a125 + a29;
  a89 = a113 * a30;
  a115 = a24 * a32;
  a89 = a89 - a115;
  a115 = a33 + a89;
  a115 = a115 - a34;
  a127 = a115 * a115;
  a107 = a24 * a30;
  a31 = a113 * a32;
  a107 = a107 + a31;
  a31 = a102 + a107;
  a31 = a31 - a40;
  a12 = a31 * a31;
  a127 = a127 + a12;
  a12 = a127 - a41;
  a12 = a12 - a43;
  a12 = a12 / a44;
  a73 = a36 * a12;
  a73 = a35 + a73;
  a122 = a73 * a115;
  a12 = a12 * a12;
  a12 = a48 - a12;
  a12 = cd_vsqrt(a12);
  a12 = a47 * a12;
  a12 = a36 * a12;
  a50 = a12 * a31;
  a122 = a122 + a50;
  a122 = a122 / a127;
  a50 = a35 * a122;
  a50 = a115 - a50;
  a73 = a73 * a31;
  a12 = a12 * a115;
  a73 = a73 - a12;
  a73 = a73 / a127;
  a127 = a35 * a73;
  a12 = a31 - a127;
  a120 = a12 * a115;
  a117 = a31 * a50;
  a120 = a120 - a117;
  a117 = a50 / a120;
  a152 = a122 * a53;
  a152 = a152 * a28;
  a152 = a152 * a55;
  a66 = a122 * a58;
  a152 = a152 - a66;
  a66 = a50 / a36;
  a154 = cd_splat(2.0) * a66;
  a154 = a154 * a61;
  a154 = a154 * a35;
  a154 = a154 * a62;
  a154 = a154 * a73;
  a95 = a19 * a107;
  a95 = a18 - a95;
  a63 = a117 * a95;
  a91 = a12 / a120;
  a143 = a19 * a89;
  a143 = a123 + a143;
  a86 = a91 * a143;
  a63 = a63 + a86;
  a154 = a154 * a63;
  a115 = a115 / a120;
  a95 = a115 * a95;
  a31 = a31 / a120;
  a143 = a31 * a143;
  a95 = a95 + a143;
  a154 = a154 * a95;
  a152 = a152 - a154;
  a154 = a66 * a61;
  a154 = a154 * a35;
  a154 = a154 * a62;
  a154 = a154 * a73;
  a143 = a95 * a95;
  a154 = a154 * a143;
  a152 = a152 + a154;
  a154 = a66 * a60;
  a120 = a154 * a28;
  a120 = a120 * a62;
  a152 = a152 + a120;
  a120 = a67 * a73;
  a152 = a152 + a120;
  a120 = a68 * a73;
  a152 = a152 + a120;
  a120 = a12 / a36;
  a86 = a69 * a120;
  a152 = a152 + a86;
  a86 = a71 * a120;
  a152 = a152 + a86;
  a86 = a72 * a73;
  a152 = a152 + a86;
  a86 = a122 * a35;
  a149 = a86 * a74;
  a152 = a152 - a149;
  a95 = a63 * a95;
  a95 = -a95;
  a95 = cd_splat(2.0) * a95;
  a149 = a62 * a120;
  a59 = a60 * a149;
  a101 = a95 * a59;
  a101 = a101 * a127;
  a152 = a152 - a101;
  a101 = a59 * a127;
  a101 = a101 * a143;
  a152 = a152 - a101;
  a101 = a66 * a62;
  a150 = a60 * a101;
  a142 = a86 * a143;
  a161 = a150 * a142;
  a152 = a152 - a161;
  a161 = a86 * a95;
  a162 = a150 * a161;
  a152 = a152 - a162;
  a149 = a61 * a149;
  a142 = a149 * a142;
  a152 = a152 - a142;
  a161 = a149 * a161;
  a152 = a152 - a161;
  a161 = a66 * a80;
  a152 = a152 - a161;
  a152 = a52 - a152;
  a142 = a117 * a152;
  a154 = a154 * a83;
  a162 = a120 * a84;
  a154 = a154 + a162;
  a162 = a120 * a85;
  a154 = a154 + a162;
  a63 = a63 * a63;
  a162 = a127 * a63;
  a163 = a162 * a59;
  a154 = a154 + a163;
  a101 = a61 * a101;
  a163 = a162 * a101;
  a154 = a154 - a163;
  a163 = a86 * a63;
  a164 = a150 * a163;
  a154 = a154 + a164;
  a164 = a149 * a163;
  a154 = a154 + a164;
  a154 = a154 - a161;
  a154 = a82 - a154;
  a161 = a115 * a154;
  a142 = a142 - a161;
  a122 = a122 * a122;
  a161 = a55 * a122;
  a164 = a56 * a161;
  a164 = a79 + a164;
  a161 = a161 * a90;
  a164 = a164 + a161;
  a73 = a73 * a73;
  a161 = a55 * a73;
  a165 = a56 * a161;
  a164 = a164 + a165;
  a161 = a90 * a161;
  a164 = a164 + a161;
  a122 = a122 * a88;
  a164 = a164 + a122;
  a73 = a73 * a88;
  a164 = a164 + a73;
  a59 = a86 * a59;
  a73 = cd_splat(2.0) * a59;
  a164 = a164 - a73;
  a86 = a86 * a101;
  a101 = cd_splat(2.0) * a86;
  a164 = a164 + a101;
  a150 = a127 * a150;
  a101 = cd_splat(2.0) * a150;
  a164 = a164 + a101;
  a127 = a127 * a149;
  a149 = cd_splat(2.0) * a127;
  a164 = a164 + a149;
  a66 = a66 * a66;
  a66 = a66 * a62;
  a149 = a77 * a66;
  a149 = a75 + a149;
  a66 = a66 * a46;
  a149 = a149 + a66;
  a120 = a120 * a120;
  a120 = a62 * a120;
  a66 = a77 * a120;
  a149 = a149 + a66;
  a120 = a46 * a120;
  a149 = a149 + a120;
  a164 = a164 + a149;
  a120 = a117 * a164;
  a86 = a86 - a59;
  a86 = a86 + a150;
  a86 = a86 + a127;
  a86 = a86 + a149;
  a127 = a115 * a86;
  a120 = a120 - a127;
  a127 = a120 * a117;
  a150 = a117 * a86;
  a59 = a115 * a149;
  a150 = a150 - a59;
  a59 = a150 * a115;
  a127 = a127 - a59;
  a59 = a50 * a95;
  a66 = a50 * a63;
  a59 = a59 + a66;
  a50 = a50 * a143;
  a59 = a59 + a50;
  a59 = a59 + a163;
  a163 = a19 * a19;
  a50 = a163 * a89;
  a59 = a59 - a50;
  a50 = a127 * a59;
  a120 = a120 * a91;
  a150 = a150 * a31;
  a120 = a120 - a150;
  a95 = a95 * a12;
  a95 = a95 + a162;
  a63 = a12 * a63;
  a95 = a95 + a63;
  a12 = a12 * a143;
  a95 = a95 + a12;
  a163 = a163 * a107;
  a95 = a95 - a163;
  a163 = a120 * a95;
  a50 = a50 + a163;
  a142 = a142 - a50;
  a125 = a125 + a142;
  a50 = a4 * a93;
  a50 = a42 + a50;
  a163 = cd_vcos(a50);
  a12 = a163 * a64;
  a143 = a4 * a151;
  a143 = a78 + a143;
  a143 = a50 + a143;
  a63 = cd_vcos(a143);
  a162 = a63 * a92;
  a150 = a12 + a162;
  a66 = a87 + a150;
  a101 = a113 * a96;
  a73 = a24 * a98;
  a101 = a101 - a73;
  a33 = a33 + a101;
  a66 = a66 - a33;
  a66 = a49 * a66;
  a50 = cd_vsin(a50);
  a33 = a64 * a50;
  a143 = cd_vsin(a143);
  a73 = a92 * a143;
  a122 = a33 + a73;
  a161 = a119 * a119;
  a161 = a161 * a135;
  a165 = a133 * a161;
  a165 = a128 + a165;
  a161 = a161 * a138;
  a165 = a165 + a161;
  a161 = a121 * a121;
  a161 = a135 * a161;
  a166 = a133 * a161;
  a165 = a165 + a166;
  a161 = a138 * a161;
  a165 = a165 + a161;
  a161 = a130 * a130;
  a166 = a141 * a161;
  a167 = a140 * a166;
  a167 = a134 + a167;
  a166 = a166 * a146;
  a167 = a167 + a166;
  a166 = a112 * a112;
  a168 = a141 * a166;
  a169 = a140 * a168;
  a167 = a167 + a169;
  a168 = a146 * a168;
  a167 = a167 + a168;
  a161 = a161 * a147;
  a167 = a167 + a161;
  a166 = a166 * a147;
  a167 = a167 + a166;
  a166 = a135 * a121;
  a161 = a137 * a166;
  a168 = a109 * a161;
  a169 = cd_splat(2.0) * a168;
  a167 = a167 - a169;
  a169 = a119 * a135;
  a170 = a132 * a169;
  a171 = a109 * a170;
  a172 = cd_splat(2.0) * a171;
  a167 = a167 + a172;
  a169 = a137 * a169;
  a172 = a70 * a169;
  a173 = cd_splat(2.0) * a172;
  a167 = a167 + a173;
  a166 = a132 * a166;
  a173 = a70 * a166;
  a174 = cd_splat(2.0) * a173;
  a167 = a167 + a174;
  a167 = a167 + a165;
  a174 = a167 * a165;
  a171 = a171 - a168;
  a171 = a171 + a172;
  a171 = a171 + a173;
  a171 = a171 + a165;
  a173 = a171 * a171;
  a174 = a174 - a173;
  a165 = a165 / a174;
  a173 = a130 * a145;
  a173 = a173 * a28;
  a173 = a173 * a141;
  a130 = a130 * a148;
  a173 = a173 - a130;
  a130 = cd_splat(2.0) * a119;
  a130 = a130 * a132;
  a130 = a130 * a64;
  a130 = a130 * a135;
  a130 = a130 * a112;
  a130 = a130 * a93;
  a130 = a130 * a151;
  a173 = a173 + a130;
  a130 = a119 * a132;
  a130 = a130 * a64;
  a130 = a130 * a135;
  a130 = a130 * a112;
  a172 = a151 * a151;
  a130 = a130 * a172;
  a173 = a173 + a130;
  a130 = a119 * a137;
  a168 = a130 * a28;
  a168 = a168 * a135;
  a173 = a173 + a168;
  a168 = a139 * a112;
  a173 = a173 + a168;
  a168 = a156 * a112;
  a173 = a173 + a168;
  a168 = a157 * a121;
  a173 = a173 + a168;
  a168 = a158 * a121;
  a173 = a173 + a168;
  a112 = a159 * a112;
  a173 = a173 + a112;
  a112 = a109 * a57;
  a173 = a173 - a112;
  a112 = a93 * a151;
  a112 = cd_splat(2.0) * a112;
  a168 = a112 * a161;
  a168 = a168 * a70;
  a173 = a173 - a168;
  a168 = a161 * a70;
  a168 = a168 * a172;
  a173 = a173 - a168;
  a172 = a109 * a172;
  a168 = a169 * a172;
  a173 = a173 - a168;
  a112 = a109 * a112;
  a168 = a169 * a112;
  a173 = a173 - a168;
  a172 = a166 * a172;
  a173 = a173 - a172;
  a112 = a166 * a112;
  a173 = a173 - a112;
  a119 = a119 * a100;
  a173 = a173 - a119;
  a173 = a153 - a173;
  a126 = a126 * a124;
  a111 = a111 * a116;
  a126 = a126 - a111;
  a173 = a173 - a126;
  a165 = a165 * a173;
  a171 = a171 / a174;
  a130 = a130 * a103;
  a126 = a121 * a155;
  a130 = a130 + a126;
  a121 = a121 * a160;
  a130 = a130 + a121;
  a121 = a93 * a93;
  a70 = a70 * a121;
  a161 = a70 * a161;
  a130 = a130 + a161;
  a70 = a70 * a170;
  a130 = a130 - a70;
  a109 = a109 * a121;
  a169 = a169 * a109;
  a130 = a130 + a169;
  a166 = a166 * a109;
  a130 = a130 + a166;
  a130 = a130 - a119;
  a130 = a94 - a130;
  a129 = a129 * a124;
  a110 = a110 * a116;
  a129 = a129 - a110;
  a130 = a130 - a129;
  a129 = a171 * a130;
  a165 = a165 - a129;
  a129 = a4 * a165;
  a129 = a104 + a129;
  a110 = a122 * a129;
  a167 = a167 / a174;
  a167 = a167 * a130;
  a171 = a171 * a173;
  a167 = a167 - a171;
  a4 = a4 * a167;
  a4 = a106 + a4;
  a171 = a73 * a4;
  a110 = a110 + a171;
  a24 = a24 * a96;
  a113 = a113 * a98;
  a24 = a24 + a113;
  a113 = a19 * a24;
  a113 = a18 - a113;
  a110 = a110 + a113;
  a110 = a99 * a110;
  a66 = a66 - a110;
  a125 = a125 + a66;
  a110 = a27 + a127;
  a113 = a125 / a110;
  a164 = a91 * a164;
  a171 = a31 * a86;
  a164 = a164 - a171;
  a117 = a164 * a117;
  a86 = a91 * a86;
  a149 = a31 * a149;
  a86 = a86 - a149;
  a115 = a86 * a115;
  a117 = a117 - a115;
  a115 = a117 / a110;
  a114 = a114 * a16;
  a149 = cd_vif0(a14, a114);
  a149 = a45 + a149;
  a149 = a149 + a108;
  a152 = a91 * a152;
  a154 = a31 * a154;
  a152 = a152 - a154;
  a59 = a117 * a59;
  a164 = a164 * a91;
  a86 = a86 * a31;
  a164 = a164 - a86;
  a95 = a164 * a95;
  a59 = a59 + a95;
  a152 = a152 - a59;
  a149 = a149 + a152;
  a59 = a76 + a122;
  a102 = a102 + a24;
  a59 = a59 - a102;
  a59 = a49 * a59;
  a102 = a150 * a129;
  a95 = a162 * a4;
  a102 = a102 + a95;
  a95 = a19 * a101;
  a95 = a123 + a95;
  a102 = a102 - a95;
  a102 = a99 * a102;
  a59 = a59 + a102;
  a149 = a149 + a59;
  a102 = a115 * a125;
  a149 = a149 - a102;
  a102 = a27 + a164;
  a95 = a115 * a115;
  a95 = a95 * a110;
  a102 = a102 - a95;
  a95 = a149 / a102;
  a164 = a89 * a164;
  a120 = a107 * a120;
  a164 = a164 - a120;
  a117 = a89 * a117;
  a127 = a107 * a127;
  a117 = a117 - a127;
  a127 = a117 / a110;
  a120 = a127 * a115;
  a120 = a120 * a110;
  a120 = a164 - a120;
  a120 = a120 / a102;
  a131 = a131 * a114;
  a131 = cd_vif0(a14, a131);
  a38 = a38 * a81;
  a14 = cd_vif0(a14, a38);
  a131 = a131 - a14;
  a131 = a65 + a131;
  a152 = a89 * a152;
  a142 = a107 * a142;
  a152 = a152 - a142;
  a131 = a131 + a152;
  a101 = a101 * a59;
  a24 = a24 * a66;
  a101 = a101 - a24;
  a131 = a131 + a101;
  a125 = a127 * a125;
  a149 = a120 * a149;
  a125 = a125 + a149;
  a131 = a131 - a125;
  a164 = a164 * a89;
  a117 = a117 * a107;
  a164 = a164 - a117;
  a164 = a26 + a164;
  a117 = a127 * a127;
  a117 = a117 * a110;
  a110 = a120 * a120;
  a110 = a110 * a102;
  a117 = a117 + a110;
  a164 = a164 - a117;
  a131 = a131 / a164;
  a120 = a120 * a131;
  a95 = a95 - a120;
  a115 = a115 * a95;
  a127 = a127 * a131;
  a115 = a115 + a127;
  a113 = a113 - a115;
  a115 = a1 * a113;
  a115 = a3 + a115;
  a37 = a37 + a115;
  a37 = a2 * a37;
  a37 = a0 + a37;
  res[0][0] = a37;
  a54 = cd_splat(2.0) * a54;
  a54 = a25 + a54;
  a37 = cd_splat(2.0) * a123;
  a54 = a54 + a37;
  a37 = a1 * a95;
  a37 = a25 + a37;
  a54 = a54 + a37;
  a54 = a2 * a54;
  a54 = a17 + a54;
  res[0][1] = a54;
  a97 = cd_splat(2.0) * a97;
  a97 = a23 + a97;
  a54 = cd_splat(2.0) * a19;
  a97 = a97 + a54;
  a54 = a1 * a131;
  a54 = a23 + a54;
  a97 = a97 + a54;
  a97 = a2 * a97;
  a97 = a8 + a97;
  res[0][2] = a97;
  a93 = cd_splat(2.0) * a93;
  a93 = a104 + a93;
  a97 = cd_splat(2.0) * a129;
  a93 = a93 + a97;
  a97 = a63 * a63;
  a97 = a97 * a135;
  a127 = a133 * a97;
  a127 = a128 + a127;
  a97 = a97 * a138;
  a127 = a127 + a97;
  a97 = a143 * a143;
  a97 = a135 * a97;
  a120 = a133 * a97;
  a127 = a127 + a120;
  a97 = a138 * a97;
  a127 = a127 + a97;
  a97 = a163 * a163;
  a120 = a141 * a97;
  a164 = a140 * a120;
  a164 = a134 + a164;
  a120 = a120 * a146;
  a164 = a164 + a120;
  a120 = a50 * a50;
  a117 = a141 * a120;
  a110 = a140 * a117;
  a164 = a164 + a110;
  a117 = a146 * a117;
  a164 = a164 + a117;
  a97 = a97 * a147;
  a164 = a164 + a97;
  a120 = a120 * a147;
  a164 = a164 + a120;
  a120 = a135 * a143;
  a97 = a137 * a120;
  a117 = a12 * a97;
  a110 = cd_splat(2.0) * a117;
  a164 = a164 - a110;
  a110 = a63 * a135;
  a102 = a132 * a110;
  a107 = a12 * a102;
  a89 = cd_splat(2.0) * a107;
  a164 = a164 + a89;
  a110 = a137 * a110;
  a89 = a33 * a110;
  a125 = cd_splat(2.0) * a89;
  a164 = a164 + a125;
  a120 = a132 * a120;
  a125 = a33 * a120;
  a149 = cd_splat(2.0) * a125;
  a164 = a164 + a149;
  a164 = a164 + a127;
  a149 = a164 * a127;
  a107 = a107 - a117;
  a107 = a107 + a89;
  a107 = a107 + a125;
  a107 = a107 + a127;
  a125 = a107 * a107;
  a149 = a149 - a125;
  a127 = a127 / a149;
  a125 = a163 * a145;
  a125 = a125 * a28;
  a125 = a125 * a141;
  a163 = a163 * a148;
  a125 = a125 - a163;
  a163 = cd_splat(2.0) * a63;
  a163 = a163 * a132;
  a163 = a163 * a64;
  a163 = a163 * a135;
  a163 = a163 * a50;
  a163 = a163 * a129;
  a163 = a163 * a4;
  a125 = a125 + a163;
  a163 = a63 * a132;
  a163 = a163 * a64;
  a163 = a163 * a135;
  a163 = a163 * a50;
  a89 = a4 * a4;
  a163 = a163 * a89;
  a125 = a125 + a163;
  a163 = a63 * a137;
  a117 = a163 * a28;
  a117 = a117 * a135;
  a125 = a125 + a117;
  a117 = a139 * a50;
  a125 = a125 + a117;
  a117 = a156 * a50;
  a125 = a125 + a117;
  a117 = a157 * a143;
  a125 = a125 + a117;
  a117 = a158 * a143;
  a125 = a125 + a117;
  a50 = a159 * a50;
  a125 = a125 + a50;
  a50 = a12 * a57;
  a125 = a125 - a50;
  a50 = a129 * a4;
  a50 = cd_splat(2.0) * a50;
  a117 = a50 * a97;
  a117 = a117 * a33;
  a125 = a125 - a117;
  a117 = a97 * a33;
  a117 = a117 * a89;
  a125 = a125 - a117;
  a89 = a12 * a89;
  a117 = a110 * a89;
  a125 = a125 - a117;
  a50 = a12 * a50;
  a117 = a110 * a50;
  a125 = a125 - a117;
  a89 = a120 * a89;
  a125 = a125 - a89;
  a50 = a120 * a50;
  a125 = a125 - a50;
  a63 = a63 * a100;
  a125 = a125 - a63;
  a125 = a153 - a125;
  a150 = a150 * a59;
  a122 = a122 * a66;
  a150 = a150 - a122;
  a125 = a125 - a150;
  a127 = a127 * a125;
  a107 = a107 / a149;
  a163 = a163 * a103;
  a150 = a143 * a155;
  a163 = a163 + a150;
  a143 = a143 * a160;
  a163 = a163 + a143;
  a143 = a129 * a129;
  a33 = a33 * a143;
  a97 = a33 * a97;
  a163 = a163 + a97;
  a33 = a33 * a102;
  a163 = a163 - a33;
  a12 = a12 * a143;
  a110 = a110 * a12;
  a163 = a163 + a110;
  a120 = a120 * a12;
  a163 = a163 + a120;
  a163 = a163 - a63;
  a163 = a94 - a163;
  a162 = a162 * a59;
  a73 = a73 * a66;
  a162 = a162 - a73;
  a163 = a163 - a162;
  a162 = a107 * a163;
  a127 = a127 - a162;
  a162 = a1 * a127;
  a162 = a104 + a162;
  a93 = a93 + a162;
  a93 = a2 * a93;
  a93 = a42 + a93;
  res[0][3] = a93;
  a151 = cd_splat(2.0) * a151;
  a151 = a106 + a151;
  a93 = cd_splat(2.0) * a4;
  a151 = a151 + a93;
  a164 = a164 / a149;
  a164 = a164 * a163;
  a107 = a107 * a125;
  a164 = a164 - a107;
  a107 = a1 * a164;
  a107 = a106 + a107;
  a151 = a151 + a107;
  a151 = a2 * a151;
  a151 = a78 + a151;
  res[0][4] = a151;
  a51 = cd_splat(2.0) * a51;
  a9 = a9 + a51;
  a113 = cd_splat(2.0) * a113;
  a9 = a9 + a113;
  a18 = a1 * a18;
  a0 = a0 + a18;
  a19 = a1 * a19;
  a8 = a8 + a19;
  a19 = cd_vcos(a8);
  a18 = a19 * a10;
  a8 = cd_vsin(a8);
  a113 = a8 * a13;
  a18 = a18 - a113;
  a113 = a0 + a18;
  a113 = a113 - a15;
  a113 = a7 * a113;
  a123 = a1 * a123;
  a17 = a17 + a123;
  a10 = a8 * a10;
  a13 = a19 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a113 = a113 + a13;
  a13 = -a113;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a113;
  a113 = a54 * a10;
  a113 = a115 - a113;
  a113 = a7 * a113;
  a20 = a54 * a18;
  a20 = a37 + a20;
  a20 = a16 * a20;
  a113 = a113 + a20;
  a22 = a22 * a113;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a29 = a19 * a30;
  a21 = a8 * a32;
  a29 = a29 - a21;
  a21 = a0 + a29;
  a21 = a21 - a34;
  a34 = a21 * a21;
  a30 = a8 * a30;
  a32 = a19 * a32;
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
  a48 = a48 - a41;
  a48 = cd_vsqrt(a48);
  a47 = a47 * a48;
  a47 = a36 * a47;
  a48 = a47 * a32;
  a43 = a43 + a48;
  a43 = a43 / a34;
  a48 = a35 * a43;
  a48 = a21 - a48;
  a44 = a44 * a32;
  a47 = a47 * a21;
  a44 = a44 - a47;
  a44 = a44 / a34;
  a34 = a35 * a44;
  a47 = a32 - a34;
  a41 = a47 * a21;
  a40 = a32 * a48;
  a41 = a41 - a40;
  a40 = a48 / a41;
  a53 = a43 * a53;
  a53 = a53 * a28;
  a53 = a53 * a55;
  a58 = a43 * a58;
  a53 = a53 - a58;
  a58 = a48 / a36;
  a22 = cd_splat(2.0) * a58;
  a22 = a22 * a61;
  a22 = a22 * a35;
  a22 = a22 * a62;
  a22 = a22 * a44;
  a113 = a54 * a30;
  a113 = a115 - a113;
  a20 = a40 * a113;
  a123 = a47 / a41;
  a15 = a54 * a29;
  a15 = a37 + a15;
  a51 = a123 * a15;
  a20 = a20 + a51;
  a22 = a22 * a20;
  a21 = a21 / a41;
  a113 = a21 * a113;
  a32 = a32 / a41;
  a15 = a32 * a15;
  a113 = a113 + a15;
  a22 = a22 * a113;
  a53 = a53 - a22;
  a22 = a58 * a61;
  a22 = a22 * a35;
  a22 = a22 * a62;
  a22 = a22 * a44;
  a15 = a113 * a113;
  a22 = a22 * a15;
  a53 = a53 + a22;
  a22 = a58 * a60;
  a41 = a22 * a28;
  a41 = a41 * a62;
  a53 = a53 + a41;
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
  a113 = a20 * a113;
  a113 = -a113;
  a113 = cd_splat(2.0) * a113;
  a74 = a62 * a36;
  a72 = a60 * a74;
  a71 = a113 * a72;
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
  a68 = a35 * a113;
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
  a53 = a40 * a52;
  a22 = a22 * a83;
  a84 = a36 * a84;
  a22 = a22 + a84;
  a85 = a36 * a85;
  a22 = a22 + a85;
  a20 = a20 * a20;
  a85 = a34 * a20;
  a84 = a85 * a72;
  a22 = a22 + a84;
  a61 = a61 * a71;
  a71 = a85 * a61;
  a22 = a22 - a71;
  a71 = a35 * a20;
  a84 = a60 * a71;
  a22 = a22 + a84;
  a84 = a74 * a71;
  a22 = a22 + a84;
  a22 = a22 - a80;
  a82 = a82 - a22;
  a22 = a21 * a82;
  a53 = a53 - a22;
  a43 = a43 * a43;
  a22 = a55 * a43;
  a80 = a56 * a22;
  a79 = a79 + a80;
  a22 = a22 * a90;
  a79 = a79 + a22;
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
  a46 = a40 * a79;
  a35 = a35 - a72;
  a35 = a35 + a60;
  a35 = a35 + a34;
  a35 = a35 + a75;
  a34 = a21 * a35;
  a46 = a46 - a34;
  a34 = a46 * a40;
  a60 = a40 * a35;
  a72 = a21 * a75;
  a60 = a60 - a72;
  a72 = a60 * a21;
  a34 = a34 - a72;
  a72 = a48 * a113;
  a62 = a48 * a20;
  a72 = a72 + a62;
  a48 = a48 * a15;
  a72 = a72 + a48;
  a72 = a72 + a71;
  a71 = a54 * a54;
  a48 = a71 * a29;
  a72 = a72 - a48;
  a48 = a34 * a72;
  a46 = a46 * a123;
  a60 = a60 * a32;
  a46 = a46 - a60;
  a113 = a113 * a47;
  a113 = a113 + a85;
  a20 = a47 * a20;
  a113 = a113 + a20;
  a47 = a47 * a15;
  a113 = a113 + a47;
  a71 = a71 * a30;
  a113 = a113 - a71;
  a71 = a46 * a113;
  a48 = a48 + a71;
  a53 = a53 - a48;
  a5 = a5 + a53;
  a129 = a1 * a129;
  a42 = a42 + a129;
  a129 = cd_vcos(a42);
  a48 = a129 * a64;
  a1 = a1 * a4;
  a78 = a78 + a1;
  a78 = a42 + a78;
  a1 = cd_vcos(a78);
  a4 = a1 * a92;
  a71 = a48 + a4;
  a87 = a87 + a71;
  a47 = a19 * a96;
  a15 = a8 * a98;
  a47 = a47 - a15;
  a0 = a0 + a47;
  a87 = a87 - a0;
  a87 = a49 * a87;
  a42 = cd_vsin(a42);
  a0 = a64 * a42;
  a78 = cd_vsin(a78);
  a92 = a92 * a78;
  a15 = a0 + a92;
  a20 = a15 * a162;
  a85 = a92 * a107;
  a20 = a20 + a85;
  a8 = a8 * a96;
  a19 = a19 * a98;
  a8 = a8 + a19;
  a19 = a54 * a8;
  a115 = a115 - a19;
  a20 = a20 + a115;
  a20 = a99 * a20;
  a87 = a87 - a20;
  a5 = a5 + a87;
  a20 = a27 + a34;
  a115 = a5 / a20;
  a79 = a123 * a79;
  a19 = a32 * a35;
  a79 = a79 - a19;
  a40 = a79 * a40;
  a35 = a123 * a35;
  a75 = a32 * a75;
  a35 = a35 - a75;
  a21 = a35 * a21;
  a40 = a40 - a21;
  a21 = a40 / a20;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a45 = a45 + a16;
  a45 = a45 + a108;
  a52 = a123 * a52;
  a82 = a32 * a82;
  a52 = a52 - a82;
  a72 = a40 * a72;
  a79 = a79 * a123;
  a35 = a35 * a32;
  a79 = a79 - a35;
  a113 = a79 * a113;
  a72 = a72 + a113;
  a52 = a52 - a72;
  a45 = a45 + a52;
  a76 = a76 + a15;
  a17 = a17 + a8;
  a76 = a76 - a17;
  a49 = a49 * a76;
  a76 = a71 * a162;
  a17 = a4 * a107;
  a76 = a76 + a17;
  a54 = a54 * a47;
  a37 = a37 + a54;
  a76 = a76 - a37;
  a99 = a99 * a76;
  a49 = a49 + a99;
  a45 = a45 + a49;
  a99 = a21 * a5;
  a45 = a45 - a99;
  a27 = a27 + a79;
  a99 = a21 * a21;
  a99 = a99 * a20;
  a27 = a27 - a99;
  a99 = a45 / a27;
  a79 = a29 * a79;
  a46 = a30 * a46;
  a79 = a79 - a46;
  a40 = a29 * a40;
  a34 = a30 * a34;
  a40 = a40 - a34;
  a34 = a40 / a20;
  a46 = a34 * a21;
  a46 = a46 * a20;
  a46 = a79 - a46;
  a46 = a46 / a27;
  a18 = a18 * a6;
  a18 = cd_vif0(a13, a18);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a18 = a18 - a13;
  a65 = a65 + a18;
  a52 = a29 * a52;
  a53 = a30 * a53;
  a52 = a52 - a53;
  a65 = a65 + a52;
  a47 = a47 * a49;
  a8 = a8 * a87;
  a47 = a47 - a8;
  a65 = a65 + a47;
  a5 = a34 * a5;
  a45 = a46 * a45;
  a5 = a5 + a45;
  a65 = a65 - a5;
  a79 = a79 * a29;
  a40 = a40 * a30;
  a79 = a79 - a40;
  a26 = a26 + a79;
  a79 = a34 * a34;
  a79 = a79 * a20;
  a20 = a46 * a46;
  a20 = a20 * a27;
  a79 = a79 + a20;
  a26 = a26 - a79;
  a65 = a65 / a26;
  a46 = a46 * a65;
  a99 = a99 - a46;
  a21 = a21 * a99;
  a34 = a34 * a65;
  a21 = a21 + a34;
  a115 = a115 - a21;
  a9 = a9 + a115;
  a9 = a2 * a9;
  a3 = a3 + a9;
  res[0][5] = a3;
  a118 = cd_splat(2.0) * a118;
  a39 = a39 + a118;
  a95 = cd_splat(2.0) * a95;
  a39 = a39 + a95;
  a39 = a39 + a99;
  a39 = a2 * a39;
  a25 = a25 + a39;
  res[0][6] = a25;
  a105 = cd_splat(2.0) * a105;
  a11 = a11 + a105;
  a131 = cd_splat(2.0) * a131;
  a11 = a11 + a131;
  a11 = a11 + a65;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][7] = a23;
  a165 = cd_splat(2.0) * a165;
  a136 = a136 + a165;
  a127 = cd_splat(2.0) * a127;
  a136 = a136 + a127;
  a127 = a1 * a1;
  a127 = a127 * a135;
  a165 = a133 * a127;
  a128 = a128 + a165;
  a127 = a127 * a138;
  a128 = a128 + a127;
  a127 = a78 * a78;
  a127 = a135 * a127;
  a133 = a133 * a127;
  a128 = a128 + a133;
  a138 = a138 * a127;
  a128 = a128 + a138;
  a138 = a129 * a129;
  a127 = a141 * a138;
  a133 = a140 * a127;
  a134 = a134 + a133;
  a127 = a127 * a146;
  a134 = a134 + a127;
  a127 = a42 * a42;
  a133 = a141 * a127;
  a140 = a140 * a133;
  a134 = a134 + a140;
  a146 = a146 * a133;
  a134 = a134 + a146;
  a138 = a138 * a147;
  a134 = a134 + a138;
  a127 = a127 * a147;
  a134 = a134 + a127;
  a127 = a135 * a78;
  a147 = a137 * a127;
  a138 = a48 * a147;
  a146 = cd_splat(2.0) * a138;
  a134 = a134 - a146;
  a146 = a1 * a135;
  a133 = a132 * a146;
  a140 = a48 * a133;
  a165 = cd_splat(2.0) * a140;
  a134 = a134 + a165;
  a146 = a137 * a146;
  a165 = a0 * a146;
  a23 = cd_splat(2.0) * a165;
  a134 = a134 + a23;
  a127 = a132 * a127;
  a23 = a0 * a127;
  a11 = cd_splat(2.0) * a23;
  a134 = a134 + a11;
  a134 = a134 + a128;
  a11 = a134 * a128;
  a140 = a140 - a138;
  a140 = a140 + a165;
  a140 = a140 + a23;
  a140 = a140 + a128;
  a23 = a140 * a140;
  a11 = a11 - a23;
  a128 = a128 / a11;
  a145 = a129 * a145;
  a145 = a145 * a28;
  a145 = a145 * a141;
  a129 = a129 * a148;
  a145 = a145 - a129;
  a129 = cd_splat(2.0) * a1;
  a129 = a129 * a132;
  a129 = a129 * a64;
  a129 = a129 * a135;
  a129 = a129 * a42;
  a129 = a129 * a162;
  a129 = a129 * a107;
  a145 = a145 + a129;
  a132 = a1 * a132;
  a132 = a132 * a64;
  a132 = a132 * a135;
  a132 = a132 * a42;
  a64 = a107 * a107;
  a132 = a132 * a64;
  a145 = a145 + a132;
  a137 = a1 * a137;
  a28 = a137 * a28;
  a28 = a28 * a135;
  a145 = a145 + a28;
  a139 = a139 * a42;
  a145 = a145 + a139;
  a156 = a156 * a42;
  a145 = a145 + a156;
  a157 = a157 * a78;
  a145 = a145 + a157;
  a158 = a158 * a78;
  a145 = a145 + a158;
  a159 = a159 * a42;
  a145 = a145 + a159;
  a57 = a48 * a57;
  a145 = a145 - a57;
  a107 = a162 * a107;
  a107 = cd_splat(2.0) * a107;
  a57 = a107 * a147;
  a57 = a57 * a0;
  a145 = a145 - a57;
  a57 = a147 * a0;
  a57 = a57 * a64;
  a145 = a145 - a57;
  a64 = a48 * a64;
  a57 = a146 * a64;
  a145 = a145 - a57;
  a107 = a48 * a107;
  a57 = a146 * a107;
  a145 = a145 - a57;
  a64 = a127 * a64;
  a145 = a145 - a64;
  a107 = a127 * a107;
  a145 = a145 - a107;
  a1 = a1 * a100;
  a145 = a145 - a1;
  a153 = a153 - a145;
  a71 = a71 * a49;
  a15 = a15 * a87;
  a71 = a71 - a15;
  a153 = a153 - a71;
  a128 = a128 * a153;
  a140 = a140 / a11;
  a137 = a137 * a103;
  a155 = a78 * a155;
  a137 = a137 + a155;
  a78 = a78 * a160;
  a137 = a137 + a78;
  a162 = a162 * a162;
  a0 = a0 * a162;
  a147 = a0 * a147;
  a137 = a137 + a147;
  a0 = a0 * a133;
  a137 = a137 - a0;
  a48 = a48 * a162;
  a146 = a146 * a48;
  a137 = a137 + a146;
  a127 = a127 * a48;
  a137 = a137 + a127;
  a137 = a137 - a1;
  a94 = a94 - a137;
  a4 = a4 * a49;
  a92 = a92 * a87;
  a4 = a4 - a92;
  a94 = a94 - a4;
  a4 = a140 * a94;
  a128 = a128 - a4;
  a136 = a136 + a128;
  a136 = a2 * a136;
  a104 = a104 + a136;
  res[0][8] = a104;
  a167 = cd_splat(2.0) * a167;
  a144 = a144 + a167;
  a164 = cd_splat(2.0) * a164;
  a144 = a144 + a164;
  a134 = a134 / a11;
  a134 = a134 * a94;
  a140 = a140 * a153;
  a134 = a134 - a140;
  a144 = a144 + a134;
  a2 = a2 * a144;
  a106 = a106 + a2;
  res[0][9] = a106;
}
static void two_arm_bar_RF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50;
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
  a16 = a16 - a12;
  a16 = cd_vsqrt(a16);
  a15 = a15 * a16;
  a15 = a8 * a15;
  a16 = a15 * a5;
  a14 = a14 + a16;
  a14 = a14 / a9;
  a16 = a7 * a14;
  a16 = a6 - a16;
  a13 = a13 * a5;
  a15 = a15 * a6;
  a13 = a13 - a15;
  a13 = a13 / a9;
  a9 = a7 * a13;
  a15 = a5 - a9;
  a12 = a15 * a6;
  a17 = a5 * a16;
  a12 = a12 - a17;
  a17 = a16 / a12;
  a18 = arg[1][0];
  a19 = arg[3][9];
  a20 = a14 * a19;
  a21 = arg[3][36];
  a20 = a20 * a21;
  a22 = arg[3][4];
  a20 = a20 * a22;
  a23 = arg[3][8];
  a24 = arg[3][37];
  a25 = a24 * a22;
  a25 = a23 * a25;
  a25 = a14 * a25;
  a20 = a20 - a25;
  a25 = a16 / a8;
  a26 = cd_splat(2.0) * a25;
  a27 = arg[3][10];
  a26 = a26 * a27;
  a26 = a26 * a7;
  a28 = arg[3][5];
  a26 = a26 * a28;
  a26 = a26 * a13;
  a29 = arg[0][5];
  a30 = arg[0][7];
  a31 = a30 * a3;
  a31 = a29 - a31;
  a32 = a17 * a31;
  a33 = a15 / a12;
  a34 = arg[0][6];
  a35 = a30 * a4;
  a35 = a34 + a35;
  a36 = a33 * a35;
  a32 = a32 + a36;
  a26 = a26 * a32;
  a6 = a6 / a12;
  a31 = a6 * a31;
  a5 = a5 / a12;
  a35 = a5 * a35;
  a31 = a31 + a35;
  a26 = a26 * a31;
  a20 = a20 - a26;
  a26 = a25 * a27;
  a26 = a26 * a7;
  a26 = a26 * a28;
  a26 = a26 * a13;
  a35 = a31 * a31;
  a26 = a26 * a35;
  a20 = a20 + a26;
  a26 = arg[3][11];
  a12 = a25 * a26;
  a36 = a12 * a21;
  a36 = a36 * a28;
  a20 = a20 + a36;
  a36 = a23 * a21;
  a36 = a36 * a22;
  a36 = a36 * a13;
  a20 = a20 + a36;
  a36 = a19 * a24;
  a36 = a36 * a22;
  a36 = a36 * a13;
  a20 = a20 + a36;
  a36 = a27 * a21;
  a36 = a36 * a28;
  a8 = a15 / a8;
  a36 = a36 * a8;
  a20 = a20 + a36;
  a36 = a26 * a24;
  a36 = a36 * a28;
  a36 = a36 * a8;
  a20 = a20 + a36;
  a36 = a21 * a7;
  a36 = a36 * a28;
  a36 = a36 * a13;
  a20 = a20 + a36;
  a7 = a14 * a7;
  a36 = a24 * a28;
  a37 = a7 * a36;
  a20 = a20 - a37;
  a31 = a32 * a31;
  a31 = -a31;
  a31 = cd_splat(2.0) * a31;
  a37 = a28 * a8;
  a38 = a26 * a37;
  a39 = a31 * a38;
  a39 = a39 * a9;
  a20 = a20 - a39;
  a39 = a38 * a9;
  a39 = a39 * a35;
  a20 = a20 - a39;
  a39 = a25 * a28;
  a40 = a26 * a39;
  a41 = a7 * a35;
  a42 = a40 * a41;
  a20 = a20 - a42;
  a42 = a7 * a31;
  a43 = a40 * a42;
  a20 = a20 - a43;
  a37 = a27 * a37;
  a41 = a37 * a41;
  a20 = a20 - a41;
  a42 = a37 * a42;
  a20 = a20 - a42;
  a42 = a27 * a36;
  a42 = a25 * a42;
  a20 = a20 - a42;
  a18 = a18 - a20;
  a20 = arg[3][6];
  a23 = a23 * a23;
  a14 = a14 * a14;
  a41 = a22 * a14;
  a43 = a23 * a41;
  a20 = a20 + a43;
  a19 = a19 * a19;
  a41 = a41 * a19;
  a20 = a20 + a41;
  a13 = a13 * a13;
  a22 = a22 * a13;
  a23 = a23 * a22;
  a20 = a20 + a23;
  a19 = a19 * a22;
  a20 = a20 + a19;
  a11 = a11 * a28;
  a14 = a14 * a11;
  a20 = a20 + a14;
  a13 = a13 * a11;
  a20 = a20 + a13;
  a13 = a7 * a38;
  a11 = cd_splat(2.0) * a13;
  a20 = a20 - a11;
  a39 = a27 * a39;
  a11 = a7 * a39;
  a14 = cd_splat(2.0) * a11;
  a20 = a20 + a14;
  a14 = a9 * a40;
  a19 = cd_splat(2.0) * a14;
  a20 = a20 + a19;
  a19 = a9 * a37;
  a22 = cd_splat(2.0) * a19;
  a20 = a20 + a22;
  a22 = arg[3][7];
  a23 = a27 * a27;
  a25 = a25 * a25;
  a25 = a25 * a28;
  a41 = a23 * a25;
  a22 = a22 + a41;
  a41 = a26 * a26;
  a25 = a25 * a41;
  a22 = a22 + a25;
  a25 = a8 * a8;
  a25 = a28 * a25;
  a23 = a23 * a25;
  a22 = a22 + a23;
  a41 = a41 * a25;
  a22 = a22 + a41;
  a20 = a20 + a22;
  a41 = arg[2][0];
  a25 = cd_splat(0.0);
  a23 = arg[4][0];
  a43 = arg[4][4];
  a44 = a2 * a43;
  a45 = arg[4][5];
  a46 = a1 * a45;
  a44 = a44 - a46;
  a46 = a0 + a44;
  a47 = arg[4][2];
  a46 = a46 - a47;
  a46 = a23 * a46;
  a47 = arg[4][1];
  a43 = a1 * a43;
  a45 = a2 * a45;
  a43 = a43 + a45;
  a45 = a10 + a43;
  a48 = arg[4][3];
  a45 = a45 - a48;
  a45 = a47 * a45;
  a46 = a46 + a45;
  a45 = -a46;
  a45 = cd_b2d(a25 < a45);
  a48 = arg[4][6];
  a48 = a48 * a46;
  a46 = arg[4][7];
  a49 = a30 * a43;
  a49 = a29 - a49;
  a49 = a23 * a49;
  a50 = a30 * a44;
  a50 = a34 + a50;
  a50 = a47 * a50;
  a49 = a49 + a50;
  a46 = a46 * a49;
  a48 = a48 + a46;
  a48 = -a48;
  a25 = cd_vfmax(a25, a48);
  a23 = a25 * a23;
  a48 = cd_vif0(a45, a23);
  a41 = a41 + a48;
  a48 = arg[3][34];
  a46 = a48 * a21;
  a41 = a41 + a46;
  a46 = a17 * a18;
  a49 = arg[1][1];
  a21 = a21 * a28;
  a12 = a12 * a21;
  a27 = a27 * a21;
  a27 = a8 * a27;
  a12 = a12 + a27;
  a26 = a26 * a36;
  a8 = a8 * a26;
  a12 = a12 + a8;
  a32 = a32 * a32;
  a9 = a9 * a32;
  a38 = a9 * a38;
  a12 = a12 + a38;
  a39 = a9 * a39;
  a12 = a12 - a39;
  a7 = a7 * a32;
  a40 = a40 * a7;
  a12 = a12 + a40;
  a37 = a37 * a7;
  a12 = a12 + a37;
  a12 = a12 - a42;
  a49 = a49 - a12;
  a12 = a6 * a49;
  a46 = a46 - a12;
  a12 = a17 * a20;
  a11 = a11 - a13;
  a11 = a11 + a14;
  a11 = a11 + a19;
  a11 = a11 + a22;
  a19 = a6 * a11;
  a12 = a12 - a19;
  a19 = a12 * a17;
  a14 = a17 * a11;
  a13 = a6 * a22;
  a14 = a14 - a13;
  a13 = a14 * a6;
  a19 = a19 - a13;
  a13 = a16 * a31;
  a42 = a16 * a32;
  a13 = a13 + a42;
  a16 = a16 * a35;
  a13 = a13 + a16;
  a13 = a13 + a7;
  a7 = a30 * a30;
  a16 = a7 * a4;
  a42 = a13 - a16;
  a37 = a19 * a42;
  a12 = a12 * a33;
  a14 = a14 * a5;
  a12 = a12 - a14;
  a31 = a31 * a15;
  a31 = a31 + a9;
  a32 = a15 * a32;
  a31 = a31 + a32;
  a15 = a15 * a35;
  a31 = a31 + a15;
  a7 = a7 * a3;
  a15 = a31 - a7;
  a35 = a12 * a15;
  a37 = a37 + a35;
  a46 = a46 - a37;
  a41 = a41 + a46;
  a37 = arg[3][31];
  a35 = arg[3][17];
  a32 = arg[0][3];
  a9 = cd_vcos(a32);
  a14 = arg[3][19];
  a9 = a9 * a14;
  a40 = arg[0][4];
  a40 = a32 + a40;
  a39 = cd_vcos(a40);
  a38 = arg[3][20];
  a39 = a39 * a38;
  a9 = a9 + a39;
  a35 = a35 + a9;
  a8 = arg[3][29];
  a26 = a2 * a8;
  a36 = arg[3][30];
  a27 = a1 * a36;
  a26 = a26 - a27;
  a0 = a0 + a26;
  a35 = a35 - a0;
  a35 = a37 * a35;
  a0 = arg[3][32];
  a32 = cd_vsin(a32);
  a14 = a14 * a32;
  a40 = cd_vsin(a40);
  a38 = a38 * a40;
  a14 = a14 + a38;
  a40 = arg[0][8];
  a32 = a14 * a40;
  a27 = arg[0][9];
  a38 = a38 * a27;
  a32 = a32 + a38;
  a1 = a1 * a8;
  a2 = a2 * a36;
  a1 = a1 + a2;
  a2 = a30 * a1;
  a29 = a29 - a2;
  a32 = a32 + a29;
  a32 = a0 * a32;
  a35 = a35 - a32;
  a41 = a41 + a35;
  a32 = a48 + a19;
  a29 = a41 / a32;
  a2 = a33 * a20;
  a36 = a5 * a11;
  a2 = a2 - a36;
  a36 = a2 * a17;
  a8 = a33 * a11;
  a38 = a5 * a22;
  a8 = a8 - a38;
  a38 = a8 * a6;
  a36 = a36 - a38;
  a38 = a36 / a32;
  a21 = arg[2][1];
  a25 = a25 * a47;
  a47 = cd_vif0(a45, a25);
  a21 = a21 + a47;
  a24 = a48 * a24;
  a21 = a21 + a24;
  a24 = a33 * a18;
  a47 = a5 * a49;
  a24 = a24 - a47;
  a42 = a36 * a42;
  a2 = a2 * a33;
  a8 = a8 * a5;
  a2 = a2 - a8;
  a15 = a2 * a15;
  a42 = a42 + a15;
  a24 = a24 - a42;
  a21 = a21 + a24;
  a42 = arg[3][18];
  a42 = a42 + a14;
  a10 = a10 + a1;
  a42 = a42 - a10;
  a37 = a37 * a42;
  a9 = a9 * a40;
  a39 = a39 * a27;
  a9 = a9 + a39;
  a30 = a30 * a26;
  a34 = a34 + a30;
  a9 = a9 - a34;
  a0 = a0 * a9;
  a37 = a37 + a0;
  a21 = a21 + a37;
  a0 = a38 * a41;
  a21 = a21 - a0;
  a48 = a48 + a2;
  a0 = a38 * a38;
  a0 = a0 * a32;
  a48 = a48 - a0;
  a0 = a21 / a48;
  a2 = a4 * a2;
  a12 = a3 * a12;
  a2 = a2 - a12;
  a36 = a4 * a36;
  a19 = a3 * a19;
  a36 = a36 - a19;
  a19 = a36 / a32;
  a12 = a19 * a38;
  a12 = a12 * a32;
  a12 = a2 - a12;
  a12 = a12 / a48;
  a9 = arg[2][2];
  a44 = a44 * a25;
  a44 = cd_vif0(a45, a44);
  a43 = a43 * a23;
  a45 = cd_vif0(a45, a43);
  a44 = a44 - a45;
  a9 = a9 + a44;
  a24 = a4 * a24;
  a46 = a3 * a46;
  a24 = a24 - a46;
  a9 = a9 + a24;
  a26 = a26 * a37;
  a1 = a1 * a35;
  a26 = a26 - a1;
  a9 = a9 + a26;
  a41 = a19 * a41;
  a21 = a12 * a21;
  a41 = a41 + a21;
  a9 = a9 - a41;
  a41 = arg[3][35];
  a2 = a2 * a4;
  a36 = a36 * a3;
  a2 = a2 - a36;
  a41 = a41 + a2;
  a2 = a19 * a19;
  a2 = a2 * a32;
  a32 = a12 * a12;
  a32 = a32 * a48;
  a2 = a2 + a32;
  a41 = a41 - a2;
  a9 = a9 / a41;
  a12 = a12 * a9;
  a0 = a0 - a12;
  a38 = a38 * a0;
  a19 = a19 * a9;
  a38 = a38 + a19;
  a29 = a29 - a38;
  a3 = a3 * a9;
  a29 = a29 - a3;
  a29 = a29 - a16;
  a29 = a29 + a13;
  a13 = a17 * a29;
  a4 = a4 * a9;
  a0 = a0 + a4;
  a0 = a0 - a7;
  a0 = a0 + a31;
  a31 = a33 * a0;
  a13 = a13 + a31;
  a20 = a20 * a13;
  a29 = a6 * a29;
  a0 = a5 * a0;
  a29 = a29 + a0;
  a0 = a11 * a29;
  a20 = a20 - a0;
  a18 = a18 - a20;
  a17 = a17 * a18;
  a11 = a11 * a13;
  a22 = a22 * a29;
  a11 = a11 - a22;
  a49 = a49 - a11;
  a6 = a6 * a49;
  a17 = a17 - a6;
  res[0][0] = a17;
  a33 = a33 * a18;
  a5 = a5 * a49;
  a33 = a33 - a5;
  res[0][1] = a33;
  res[0][2] = a35;
  res[0][3] = a37;
}
static void two_arm_bar_RF_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105, a106, a107, a108, a109, a110, a111;
  cdv a112, a113, a114, a115, a116, a117, a118, a119, a120, a121;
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
  a21 = a21 - a22;
  a21 = cd_vsqrt(a21);
  a20 = a20 * a21;
  a21 = a1 * a20;
  a22 = a21 * a11;
  a19 = a19 - a22;
  a19 = a19 / a12;
  a18 = a18 * a11;
  a21 = a21 * a15;
  a18 = a18 + a21;
  a18 = a18 / a12;
  a12 = cd_vatan2(a19, a18);
  a21 = cd_splat(6.283185307179586);
  a22 = arg[1][0];
  a22 = a12 - a22;
  a23 = cd_splat(3.141592653589793);
  a22 = a22 + a23;
  a22 = a22 / a21;
  a22 = cd_vfloor(a22);
  a22 = a21 * a22;
  a12 = a12 - a22;
  res[0][0] = a12;
  a20 = cd_vatan2(a20, a17);
  a17 = arg[1][1];
  a17 = a20 - a17;
  a17 = a17 + a23;
  a17 = a17 / a21;
  a17 = cd_vfloor(a17);
  a21 = a21 * a17;
  a20 = a20 - a21;
  res[0][1] = a20;
  a21 = arg[0][3];
  res[0][2] = a21;
  a17 = arg[0][4];
  res[0][3] = a17;
  res[0][4] = a2;
  res[0][5] = a13;
  res[0][6] = a3;
  a3 = a0 * a18;
  a3 = a11 - a3;
  a23 = a0 * a19;
  a22 = a15 - a23;
  a24 = a22 * a11;
  a25 = a15 * a3;
  a24 = a24 - a25;
  a25 = a3 / a24;
  a26 = arg[0][5];
  a27 = arg[0][7];
  a28 = a27 * a5;
  a28 = a26 - a28;
  a29 = a25 * a28;
  a30 = a22 / a24;
  a31 = arg[0][6];
  a32 = a27 * a6;
  a32 = a31 + a32;
  a33 = a30 * a32;
  a29 = a29 + a33;
  res[0][7] = a29;
  a11 = a11 / a24;
  a28 = a11 * a28;
  a15 = a15 / a24;
  a32 = a15 * a32;
  a28 = a28 + a32;
  a32 = -a28;
  res[0][8] = a32;
  a32 = arg[0][8];
  res[0][9] = a32;
  a24 = arg[0][9];
  res[0][10] = a24;
  res[0][11] = a26;
  res[0][12] = a31;
  res[0][13] = a27;
  a33 = arg[2][0];
  a34 = arg[4][9];
  a35 = a18 * a34;
  a36 = arg[4][36];
  a37 = a35 * a36;
  a38 = arg[4][4];
  a37 = a37 * a38;
  a39 = arg[4][8];
  a40 = arg[4][37];
  a41 = a40 * a38;
  a42 = a39 * a41;
  a43 = a18 * a42;
  a37 = a37 - a43;
  a43 = a3 / a1;
  a44 = cd_splat(2.0) * a43;
  a45 = arg[4][10];
  a44 = a44 * a45;
  a44 = a44 * a0;
  a46 = arg[4][5];
  a44 = a44 * a46;
  a44 = a44 * a19;
  a44 = a44 * a29;
  a44 = a44 * a28;
  a37 = a37 - a44;
  a44 = a43 * a45;
  a44 = a44 * a0;
  a44 = a44 * a46;
  a44 = a44 * a19;
  a47 = a28 * a28;
  a44 = a44 * a47;
  a37 = a37 + a44;
  a44 = arg[4][11];
  a48 = a43 * a44;
  a49 = a48 * a36;
  a49 = a49 * a46;
  a37 = a37 + a49;
  a49 = a39 * a36;
  a49 = a49 * a38;
  a49 = a49 * a19;
  a37 = a37 + a49;
  a49 = a34 * a40;
  a49 = a49 * a38;
  a49 = a49 * a19;
  a37 = a37 + a49;
  a49 = a45 * a36;
  a49 = a49 * a46;
  a50 = a22 / a1;
  a49 = a49 * a50;
  a37 = a37 + a49;
  a49 = a44 * a40;
  a49 = a49 * a46;
  a49 = a49 * a50;
  a37 = a37 + a49;
  a49 = a36 * a0;
  a49 = a49 * a46;
  a49 = a49 * a19;
  a37 = a37 + a49;
  a49 = a18 * a0;
  a51 = a40 * a46;
  a52 = a49 * a51;
  a37 = a37 - a52;
  a28 = a29 * a28;
  a52 = -a28;
  a52 = cd_splat(2.0) * a52;
  a53 = a46 * a50;
  a54 = a44 * a53;
  a55 = a52 * a54;
  a55 = a55 * a23;
  a37 = a37 - a55;
  a55 = a54 * a23;
  a55 = a55 * a47;
  a37 = a37 - a55;
  a55 = a43 * a46;
  a56 = a44 * a55;
  a57 = a49 * a47;
  a58 = a56 * a57;
  a37 = a37 - a58;
  a58 = a49 * a52;
  a59 = a56 * a58;
  a37 = a37 - a59;
  a53 = a45 * a53;
  a57 = a53 * a57;
  a37 = a37 - a57;
  a58 = a53 * a58;
  a37 = a37 - a58;
  a58 = a45 * a51;
  a57 = a43 * a58;
  a37 = a37 - a57;
  a33 = a33 - a37;
  a37 = arg[4][6];
  a59 = a39 * a39;
  a60 = a18 * a18;
  a61 = a38 * a60;
  a62 = a59 * a61;
  a63 = a37 + a62;
  a64 = a34 * a34;
  a61 = a61 * a64;
  a63 = a63 + a61;
  a65 = a19 * a19;
  a66 = a38 * a65;
  a59 = a59 * a66;
  a63 = a63 + a59;
  a64 = a64 * a66;
  a63 = a63 + a64;
  a16 = a16 * a46;
  a60 = a60 * a16;
  a63 = a63 + a60;
  a65 = a65 * a16;
  a63 = a63 + a65;
  a16 = a49 * a54;
  a66 = cd_splat(2.0) * a16;
  a63 = a63 - a66;
  a55 = a45 * a55;
  a66 = a49 * a55;
  a67 = cd_splat(2.0) * a66;
  a63 = a63 + a67;
  a67 = a23 * a56;
  a68 = cd_splat(2.0) * a67;
  a63 = a63 + a68;
  a68 = a23 * a53;
  a69 = cd_splat(2.0) * a68;
  a63 = a63 + a69;
  a69 = arg[4][7];
  a70 = a45 * a45;
  a71 = a43 * a43;
  a71 = a71 * a46;
  a72 = a70 * a71;
  a73 = a69 + a72;
  a74 = a44 * a44;
  a71 = a71 * a74;
  a73 = a73 + a71;
  a75 = a50 * a50;
  a75 = a46 * a75;
  a70 = a70 * a75;
  a73 = a73 + a70;
  a74 = a74 * a75;
  a73 = a73 + a74;
  a63 = a63 + a73;
  a75 = arg[3][0];
  a76 = cd_splat(0.0);
  a77 = arg[5][0];
  a78 = arg[5][4];
  a79 = a4 * a78;
  a80 = arg[5][5];
  a81 = a7 * a80;
  a79 = a79 - a81;
  a81 = a2 + a79;
  a82 = arg[5][2];
  a82 = a81 - a82;
  a82 = a77 * a82;
  a83 = arg[5][1];
  a78 = a7 * a78;
  a80 = a4 * a80;
  a78 = a78 + a80;
  a80 = a13 + a78;
  a84 = arg[5][3];
  a84 = a80 - a84;
  a84 = a83 * a84;
  a82 = a82 + a84;
  a84 = -a82;
  a85 = cd_b2d(a76 < a84);
  a86 = arg[5][6];
  a86 = a86 * a82;
  a82 = arg[5][7];
  a87 = a27 * a78;
  a87 = a26 - a87;
  a87 = a77 * a87;
  a88 = a27 * a79;
  a88 = a31 + a88;
  a88 = a83 * a88;
  a87 = a87 + a88;
  a82 = a82 * a87;
  a86 = a86 + a82;
  a86 = -a86;
  a86 = cd_vfmax(a76, a86);
  a77 = a86 * a77;
  a82 = cd_vif0(a85, a77);
  a75 = a75 + a82;
  a87 = arg[4][34];
  a88 = a87 * a36;
  a75 = a75 + a88;
  a88 = a25 * a33;
  a89 = arg[2][1];
  a90 = a36 * a46;
  a48 = a48 * a90;
  a45 = a45 * a90;
  a91 = a50 * a45;
  a48 = a48 + a91;
  a91 = a44 * a51;
  a92 = a50 * a91;
  a48 = a48 + a92;
  a29 = a29 * a29;
  a92 = a23 * a29;
  a93 = a92 * a54;
  a48 = a48 + a93;
  a93 = a92 * a55;
  a48 = a48 - a93;
  a93 = a49 * a29;
  a94 = a56 * a93;
  a48 = a48 + a94;
  a94 = a53 * a93;
  a48 = a48 + a94;
  a48 = a48 - a57;
  a89 = a89 - a48;
  a48 = a11 * a89;
  a88 = a88 - a48;
  a48 = a25 * a63;
  a57 = a66 - a16;
  a57 = a57 + a67;
  a57 = a57 + a68;
  a57 = a57 + a73;
  a94 = a11 * a57;
  a48 = a48 - a94;
  a94 = a48 * a25;
  a95 = a25 * a57;
  a96 = a11 * a73;
  a95 = a95 - a96;
  a96 = a95 * a11;
  a94 = a94 - a96;
  a96 = a3 * a52;
  a97 = a3 * a29;
  a96 = a96 + a97;
  a3 = a3 * a47;
  a96 = a96 + a3;
  a96 = a96 + a93;
  a3 = a27 * a27;
  a97 = a3 * a6;
  a98 = a96 - a97;
  a99 = a94 * a98;
  a48 = a48 * a30;
  a95 = a95 * a15;
  a48 = a48 - a95;
  a52 = a52 * a22;
  a52 = a52 + a92;
  a95 = a22 * a29;
  a52 = a52 + a95;
  a22 = a22 * a47;
  a52 = a52 + a22;
  a22 = a3 * a5;
  a95 = a52 - a22;
  a100 = a48 * a95;
  a99 = a99 + a100;
  a88 = a88 - a99;
  a75 = a75 + a88;
  a99 = arg[4][31];
  a100 = arg[4][17];
  a101 = cd_vcos(a21);
  a102 = arg[4][19];
  a103 = a101 * a102;
  a17 = a21 + a17;
  a104 = cd_vcos(a17);
  a105 = arg[4][20];
  a106 = a104 * a105;
  a107 = a103 + a106;
  a108 = a100 + a107;
  a109 = arg[4][29];
  a110 = a4 * a109;
  a111 = arg[4][30];
  a112 = a7 * a111;
  a110 = a110 - a112;
  a112 = a2 + a110;
  a112 = a108 - a112;
  a113 = a99 * a112;
  a114 = arg[4][32];
  a21 = cd_vsin(a21);
  a115 = a102 * a21;
  a17 = cd_vsin(a17);
  a105 = a105 * a17;
  a116 = a115 + a105;
  a117 = a116 * a32;
  a105 = a105 * a24;
  a117 = a117 + a105;
  a7 = a7 * a109;
  a4 = a4 * a111;
  a7 = a7 + a4;
  a4 = a27 * a7;
  a4 = a26 - a4;
  a117 = a117 + a4;
  a117 = a114 * a117;
  a113 = a113 - a117;
  a75 = a75 + a113;
  a117 = a87 + a94;
  a4 = a75 / a117;
  a111 = a30 * a63;
  a109 = a15 * a57;
  a111 = a111 - a109;
  a109 = a111 * a25;
  a105 = a30 * a57;
  a118 = a15 * a73;
  a105 = a105 - a118;
  a118 = a105 * a11;
  a109 = a109 - a118;
  a118 = a109 / a117;
  a119 = arg[3][1];
  a86 = a86 * a83;
  a83 = cd_vif0(a85, a86);
  a119 = a119 + a83;
  a120 = a87 * a40;
  a119 = a119 + a120;
  a120 = a30 * a33;
  a121 = a15 * a89;
  a120 = a120 - a121;
  a98 = a109 * a98;
  a111 = a111 * a30;
  a105 = a105 * a15;
  a111 = a111 - a105;
  a95 = a111 * a95;
  a98 = a98 + a95;
  a120 = a120 - a98;
  a119 = a119 + a120;
  a98 = arg[4][18];
  a116 = a98 + a116;
  a95 = a13 + a7;
  a95 = a116 - a95;
  a105 = a99 * a95;
  a107 = a107 * a32;
  a106 = a106 * a24;
  a107 = a107 + a106;
  a27 = a27 * a110;
  a27 = a31 + a27;
  a107 = a107 - a27;
  a114 = a114 * a107;
  a105 = a105 + a114;
  a119 = a119 + a105;
  a114 = a118 * a75;
  a119 = a119 - a114;
  a114 = a87 + a111;
  a107 = a118 * a118;
  a107 = a107 * a117;
  a114 = a114 - a107;
  a107 = a119 / a114;
  a111 = a6 * a111;
  a48 = a5 * a48;
  a111 = a111 - a48;
  a109 = a6 * a109;
  a94 = a5 * a94;
  a109 = a109 - a94;
  a94 = a109 / a117;
  a48 = a94 * a118;
  a48 = a48 * a117;
  a48 = a111 - a48;
  a48 = a48 / a114;
  a27 = arg[3][2];
  a79 = a79 * a86;
  a79 = cd_vif0(a85, a79);
  a78 = a78 * a77;
  a85 = cd_vif0(a85, a78);
  a79 = a79 - a85;
  a27 = a27 + a79;
  a120 = a6 * a120;
  a88 = a5 * a88;
  a120 = a120 - a88;
  a27 = a27 + a120;
  a120 = a110 * a105;
  a88 = a7 * a113;
  a120 = a120 - a88;
  a27 = a27 + a120;
  a75 = a94 * a75;
  a119 = a48 * a119;
  a75 = a75 + a119;
  a27 = a27 - a75;
  a75 = arg[4][35];
  a111 = a111 * a6;
  a109 = a109 * a5;
  a111 = a111 - a109;
  a111 = a75 + a111;
  a109 = a94 * a94;
  a109 = a109 * a117;
  a117 = a48 * a48;
  a117 = a117 * a114;
  a109 = a109 + a117;
  a111 = a111 - a109;
  a27 = a27 / a111;
  a48 = a48 * a27;
  a107 = a107 - a48;
  a118 = a118 * a107;
  a94 = a94 * a27;
  a118 = a118 + a94;
  a4 = a4 - a118;
  a118 = a5 * a27;
  a4 = a4 - a118;
  a4 = a4 - a97;
  a4 = a4 + a96;
  a96 = a25 * a4;
  a27 = a6 * a27;
  a107 = a107 + a27;
  a107 = a107 - a22;
  a107 = a107 + a52;
  a52 = a30 * a107;
  a96 = a96 + a52;
  a63 = a63 * a96;
  a4 = a11 * a4;
  a107 = a15 * a107;
  a4 = a4 + a107;
  a107 = a57 * a4;
  a63 = a63 - a107;
  a33 = a33 - a63;
  a25 = a25 * a33;
  a57 = a57 * a96;
  a73 = a73 * a4;
  a57 = a57 - a73;
  a89 = a89 - a57;
  a11 = a11 * a89;
  a25 = a25 - a11;
  res[0][14] = a25;
  a30 = a30 * a33;
  a15 = a15 * a89;
  a30 = a30 - a15;
  res[0][15] = a30;
  res[0][16] = a113;
  res[0][17] = a105;
  a110 = a110 - a6;
  a6 = a110 * a110;
  a7 = a7 - a5;
  a5 = a7 * a7;
  a6 = a6 + a5;
  a6 = cd_vsqrt(a6);
  a110 = a110 / a6;
  a5 = a110 * a110;
  a7 = a7 / a6;
  a6 = a7 * a7;
  a15 = a5 + a6;
  a15 = a15 + a5;
  a15 = a15 + a6;
  a110 = a110 / a15;
  a113 = a110 * a113;
  a110 = a110 * a25;
  a7 = a7 / a15;
  a30 = a7 * a30;
  a110 = a110 + a30;
  a113 = a113 - a110;
  a7 = a7 * a105;
  a113 = a113 + a7;
  res[0][18] = a113;
  a113 = cd_splat(0.5);
  a7 = a113 * a87;
  a26 = a26 * a26;
  a31 = a31 * a31;
  a26 = a26 + a31;
  a7 = a7 * a26;
  a75 = a113 * a75;
  a75 = a75 * a3;
  a7 = a7 + a75;
  a2 = a36 * a2;
  a13 = a40 * a13;
  a2 = a2 + a13;
  a87 = a87 * a2;
  a7 = a7 - a87;
  a29 = a113 * a29;
  a37 = a37 * a29;
  a87 = a69 * a29;
  a37 = a37 + a87;
  a47 = a113 * a47;
  a87 = a69 * a47;
  a37 = a37 + a87;
  a69 = a69 * a28;
  a37 = a37 - a69;
  a56 = a92 * a56;
  a37 = a37 + a56;
  a92 = a92 * a53;
  a37 = a37 + a92;
  a62 = a62 * a29;
  a37 = a37 + a62;
  a61 = a61 * a29;
  a37 = a37 + a61;
  a59 = a59 * a29;
  a37 = a37 + a59;
  a64 = a64 * a29;
  a37 = a37 + a64;
  a60 = a60 * a29;
  a37 = a37 + a60;
  a65 = a65 * a29;
  a37 = a37 + a65;
  a54 = a54 * a93;
  a37 = a37 - a54;
  a16 = a16 * a28;
  a37 = a37 + a16;
  a55 = a55 * a93;
  a37 = a37 + a55;
  a66 = a66 * a28;
  a37 = a37 - a66;
  a67 = a67 * a28;
  a37 = a37 - a67;
  a68 = a68 * a28;
  a37 = a37 - a68;
  a68 = a72 * a29;
  a37 = a37 + a68;
  a68 = a72 * a47;
  a37 = a37 + a68;
  a72 = a72 * a28;
  a37 = a37 - a72;
  a72 = a71 * a29;
  a37 = a37 + a72;
  a72 = a71 * a47;
  a37 = a37 + a72;
  a71 = a71 * a28;
  a37 = a37 - a71;
  a71 = a70 * a29;
  a37 = a37 + a71;
  a71 = a70 * a47;
  a37 = a37 + a71;
  a70 = a70 * a28;
  a37 = a37 - a70;
  a29 = a74 * a29;
  a37 = a37 + a29;
  a47 = a74 * a47;
  a37 = a37 + a47;
  a74 = a74 * a28;
  a37 = a37 - a74;
  a7 = a7 + a37;
  a34 = a34 * a36;
  a34 = a34 * a38;
  a34 = a34 * a19;
  a18 = a18 * a39;
  a18 = a18 * a36;
  a18 = a18 * a38;
  a35 = a35 * a41;
  a18 = a18 + a35;
  a45 = a43 * a45;
  a18 = a18 + a45;
  a43 = a43 * a91;
  a18 = a18 + a43;
  a34 = a34 - a18;
  a44 = a44 * a36;
  a44 = a44 * a46;
  a44 = a44 * a50;
  a34 = a34 + a44;
  a44 = a10 * a36;
  a18 = a38 * a44;
  a34 = a34 - a18;
  a18 = a14 * a40;
  a38 = a38 * a18;
  a34 = a34 - a38;
  a44 = a46 * a44;
  a34 = a34 - a44;
  a46 = a46 * a18;
  a34 = a34 - a46;
  a19 = a19 * a42;
  a34 = a34 - a19;
  a50 = a50 * a58;
  a34 = a34 - a50;
  a49 = a49 * a90;
  a34 = a34 - a49;
  a23 = a23 * a51;
  a34 = a34 - a23;
  a7 = a7 + a34;
  a34 = arg[4][23];
  a23 = a32 * a32;
  a51 = a113 * a23;
  a34 = a34 * a51;
  a49 = arg[4][24];
  a90 = a49 * a51;
  a34 = a34 + a90;
  a90 = a24 * a24;
  a90 = a113 * a90;
  a50 = a49 * a90;
  a34 = a34 + a50;
  a32 = a32 * a24;
  a49 = a49 * a32;
  a34 = a34 + a49;
  a49 = a115 * a23;
  a24 = arg[4][28];
  a50 = arg[4][22];
  a58 = a104 * a50;
  a19 = a24 * a58;
  a42 = a49 * a19;
  a34 = a34 + a42;
  a42 = arg[4][27];
  a46 = a50 * a17;
  a18 = a42 * a46;
  a49 = a49 * a18;
  a34 = a34 + a49;
  a49 = arg[4][25];
  a44 = a49 * a49;
  a38 = arg[4][21];
  a43 = a101 * a101;
  a91 = a38 * a43;
  a45 = a44 * a91;
  a45 = a45 * a51;
  a34 = a34 + a45;
  a45 = arg[4][26];
  a35 = a45 * a45;
  a91 = a91 * a35;
  a91 = a91 * a51;
  a34 = a34 + a91;
  a91 = a21 * a21;
  a41 = a38 * a91;
  a44 = a44 * a41;
  a44 = a44 * a51;
  a34 = a34 + a44;
  a35 = a35 * a41;
  a35 = a35 * a51;
  a34 = a34 + a35;
  a102 = a102 * a102;
  a102 = a102 * a50;
  a43 = a43 * a102;
  a43 = a43 * a51;
  a34 = a34 + a43;
  a91 = a91 * a102;
  a91 = a91 * a51;
  a34 = a34 + a91;
  a46 = a24 * a46;
  a23 = a103 * a23;
  a91 = a46 * a23;
  a34 = a34 - a91;
  a46 = a103 * a46;
  a46 = a46 * a32;
  a34 = a34 - a46;
  a58 = a42 * a58;
  a23 = a58 * a23;
  a34 = a34 + a23;
  a58 = a103 * a58;
  a58 = a58 * a32;
  a34 = a34 + a58;
  a19 = a115 * a19;
  a19 = a19 * a32;
  a34 = a34 + a19;
  a18 = a115 * a18;
  a18 = a18 * a32;
  a34 = a34 + a18;
  a18 = a42 * a42;
  a19 = a104 * a104;
  a19 = a19 * a50;
  a58 = a18 * a19;
  a23 = a58 * a51;
  a34 = a34 + a23;
  a23 = a58 * a90;
  a34 = a34 + a23;
  a58 = a58 * a32;
  a34 = a34 + a58;
  a58 = a24 * a24;
  a19 = a19 * a58;
  a23 = a19 * a51;
  a34 = a34 + a23;
  a23 = a19 * a90;
  a34 = a34 + a23;
  a19 = a19 * a32;
  a34 = a34 + a19;
  a19 = a17 * a17;
  a19 = a50 * a19;
  a18 = a18 * a19;
  a23 = a18 * a51;
  a34 = a34 + a23;
  a23 = a18 * a90;
  a34 = a34 + a23;
  a18 = a18 * a32;
  a34 = a34 + a18;
  a58 = a58 * a19;
  a51 = a58 * a51;
  a34 = a34 + a51;
  a90 = a58 * a90;
  a34 = a34 + a90;
  a58 = a58 * a32;
  a34 = a34 + a58;
  a7 = a7 + a34;
  a34 = a45 * a36;
  a34 = a34 * a38;
  a34 = a34 * a21;
  a58 = a101 * a49;
  a58 = a58 * a36;
  a58 = a58 * a38;
  a101 = a101 * a45;
  a45 = a40 * a38;
  a101 = a101 * a45;
  a58 = a58 + a101;
  a101 = a36 * a50;
  a32 = a42 * a101;
  a32 = a104 * a32;
  a58 = a58 + a32;
  a32 = a40 * a50;
  a90 = a24 * a32;
  a104 = a104 * a90;
  a58 = a58 + a104;
  a34 = a34 - a58;
  a24 = a24 * a36;
  a24 = a24 * a50;
  a24 = a24 * a17;
  a34 = a34 + a24;
  a100 = a100 * a36;
  a36 = a38 * a100;
  a34 = a34 - a36;
  a98 = a98 * a40;
  a38 = a38 * a98;
  a34 = a34 - a38;
  a100 = a50 * a100;
  a34 = a34 - a100;
  a50 = a50 * a98;
  a34 = a34 - a50;
  a49 = a49 * a45;
  a21 = a21 * a49;
  a34 = a34 - a21;
  a42 = a42 * a32;
  a17 = a17 * a42;
  a34 = a34 - a17;
  a103 = a103 * a101;
  a34 = a34 - a103;
  a115 = a115 * a32;
  a34 = a34 - a115;
  a7 = a7 + a34;
  a113 = a113 * a99;
  a112 = a112 * a112;
  a95 = a95 * a95;
  a112 = a112 + a95;
  a113 = a113 * a112;
  a7 = a7 + a113;
  res[0][19] = a7;
  a7 = cd_vcos(a12);
  a7 = a0 * a7;
  a10 = a10 + a7;
  a20 = a12 + a20;
  a7 = cd_vcos(a20);
  a7 = a1 * a7;
  a10 = a10 + a7;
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
  a76 = cd_vfmax(a76, a10);
  res[0][20] = a76;
  res[0][21] = a9;
  res[0][22] = a8;
  res[0][23] = a108;
  res[0][24] = a116;
  res[0][25] = a82;
  res[0][26] = a83;
  res[0][27] = a81;
  res[0][28] = a80;
  res[0][29] = a84;
}
/* Lane kernels of two_arm_bar_control_batch.c (linked into the same library). */
void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_mic_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_aoc_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_oic_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_RF, scalar and batch (template derive/templates/run_common.c).
 * ------------------------------------------------------------------------------------------- */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define two_arm_bar_RF_NA 2
#define two_arm_bar_RF_NQ 7
#define two_arm_bar_RF_NZ 5
#define two_arm_bar_RF_NY (2 * 5)
#define two_arm_bar_RF_NL 1
#define two_arm_bar_RF_NP 38

static const int two_arm_bar_RF_rigid[2] = {1, 0};

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long two_arm_bar_RF_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 2; ++i) {
    if (two_arm_bar_RF_rigid[i]) {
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
static long long two_arm_bar_RF_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 2; ++i)
    if (two_arm_bar_RF_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
  return status;
}

/* Summary metrics (manifest "metric_names", definitions: coopdyn.metrics) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s. */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real tau_arm[2];
  long long n, late, after, ieq_n, infl_n;
} two_arm_bar_RF_acc;

static void two_arm_bar_RF_acc_init(two_arm_bar_RF_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void two_arm_bar_RF_acc_row(two_arm_bar_RF_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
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

static void two_arm_bar_RF_acc_finish(const two_arm_bar_RF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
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
 * Batch of controlled runs of two_arm_bar_RF with the mic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RF_mic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RF_mic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RF_mic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 5, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_RF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RF_acc_init(&acc[l]);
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
#define two_arm_bar_RF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_RF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_RF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RF_blame_divergence(s2l, &bad);
          two_arm_bar_RF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RF with the aoc law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RF_aoc_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RF_aoc_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RF_aoc_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 5, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_RF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RF_acc_init(&acc[l]);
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
#define two_arm_bar_RF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_RF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_RF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RF_blame_divergence(s2l, &bad);
          two_arm_bar_RF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RF with the oic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RF_oic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RF_oic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RF_oic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 5, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_RF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RF_acc_init(&acc[l]);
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
#define two_arm_bar_RF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_RF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_RF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_RF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_RF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_RF_blame_divergence(s2l, &bad);
          two_arm_bar_RF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_RF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of two_arm_bar_RF (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 10 minimal-state values, NR = 4 reference angles,
 * NQ = 7 coordinates, NS = 2 elbow sines, NT = 4 torques, 3 wrench values,
 * NP = 38 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as two_arm_bar_RF_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} two_arm_bar_RF_stepper_t;

CASADI_SYMBOL_EXPORT long long two_arm_bar_RF_stepper_sizes(long long* out)
{
  out[0] = sizeof(two_arm_bar_RF_stepper_t); out[1] = 10; out[2] = 4; out[3] = 7; out[4] = 2;
  out[5] = 4; out[6] = 38; out[7] = 8; out[8] = 31; out[9] = 30;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of two_arm_bar_RF over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what two_arm_bar_RF_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long two_arm_bar_RF_stepper_init_v(two_arm_bar_RF_stepper_t* c)
{
  enum { W = CD_LANES, NY = 10, NR = 4, NQ = 7, NS = 2, NP = 38 };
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
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RF_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = two_arm_bar_RF_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long two_arm_bar_RF_stepper_step_v(two_arm_bar_RF_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 10, NR = 4, NQ = 7, NS = 2, NT = 4, NP = 38,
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
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = two_arm_bar_RF_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_RF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = two_arm_bar_RF_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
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

/* As two_arm_bar_RF_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void two_arm_bar_RF_stepper_observe_v(two_arm_bar_RF_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 10, NR = 4, NT = 4, NP = 38, NWP = 8, NROW = 30 };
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
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RF_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of the mic law for every running member of a two_arm_bar_RF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RF_fmeas), the law (two_arm_bar_mic) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RF_mic_sample_v(two_arm_bar_RF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 10, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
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
      two_arm_bar_RF_fmeas_v(a, o);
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
 * Control sample of the aoc law for every running member of a two_arm_bar_RF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RF_fmeas), the law (two_arm_bar_aoc) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RF_aoc_sample_v(two_arm_bar_RF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 10, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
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
      two_arm_bar_RF_fmeas_v(a, o);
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
 * Control sample of the oic law for every running member of a two_arm_bar_RF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RF_fmeas), the law (two_arm_bar_oic) and the path (two_arm_bar_path). cp (NCP) and
 * pp (NPP) are shared; t_int is (n, NL) member-major. Outputs, member-major, written for running
 * members only (status 0): law_tau (n, NT), t_des, t_err (n, NL), ee_des (n, 4),
 * pose_des, vel_des (n, 3).
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RF_oic_sample_v(two_arm_bar_RF_stepper_t* c, long long measure, const casadi_real* cp,
    const casadi_real* pp, const casadi_real* t_int, casadi_real* law_tau, casadi_real* t_des, casadi_real* t_err,
    casadi_real* ee_des, casadi_real* pose_des, casadi_real* vel_des)
{
  enum { W = CD_LANES, NY = 10, NQ = 7, NT = 4, NP = 38, NWP = 8, NL = 1,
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
      two_arm_bar_RF_fmeas_v(a, o);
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

CASADI_SYMBOL_EXPORT int two_arm_bar_RF_batch_lanes(void) { return CD_LANES; }
