/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps RF.
 * inputs hash 88a8468d94ef606b; `make generate` rebuilds it from derive/ and the system file. */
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
  cdv a160, a161, a162, a163, a164, a165, a166, a167, a168, a169, a170, a171, a172, a173, a174, a175;
  cdv a176, a177, a178, a179, a180, a181, a182, a183;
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
  a89 = a89 * a38;
  a75 = a75 - a89;
  a89 = a59 * a75;
  a49 = a49 + a89;
  a83 = a83 - a49;
  a26 = a26 + a83;
  a49 = arg[3][35];
  a89 = arg[3][21];
  a42 = arg[0][3];
  a66 = cd_vcos(a42);
  a64 = arg[3][23];
  a88 = a66 * a64;
  a79 = arg[0][4];
  a94 = a42 + a79;
  a95 = cd_vcos(a94);
  a96 = arg[3][24];
  a97 = a95 * a96;
  a98 = a88 + a97;
  a99 = a89 + a98;
  a100 = arg[3][33];
  a101 = a9 * a100;
  a102 = arg[3][34];
  a103 = a12 * a102;
  a101 = a101 - a103;
  a103 = a0 + a101;
  a99 = a99 - a103;
  a99 = a49 * a99;
  a103 = arg[3][36];
  a104 = cd_vsin(a42);
  a105 = a64 * a104;
  a94 = cd_vsin(a94);
  a106 = a96 * a94;
  a107 = a105 + a106;
  a108 = arg[0][8];
  a109 = a107 * a108;
  a110 = arg[0][9];
  a111 = a106 * a110;
  a109 = a109 + a111;
  a12 = a12 * a100;
  a9 = a9 * a102;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a109 = a109 + a9;
  a109 = a103 * a109;
  a99 = a99 - a109;
  a26 = a26 + a99;
  a109 = a27 + a37;
  a9 = a26 / a109;
  a91 = a65 * a91;
  a111 = a39 * a73;
  a91 = a91 - a111;
  a51 = a91 * a51;
  a73 = a65 * a73;
  a45 = a39 * a45;
  a73 = a73 - a45;
  a33 = a73 * a33;
  a51 = a51 - a33;
  a33 = a51 / a109;
  a45 = arg[2][1];
  a14 = a14 * a16;
  a111 = cd_vif0(a19, a14);
  a111 = a45 + a111;
  a112 = a27 * a57;
  a111 = a111 + a112;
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
  a111 = a111 + a54;
  a93 = arg[3][22];
  a75 = a93 + a107;
  a73 = a17 + a12;
  a75 = a75 - a73;
  a75 = a49 * a75;
  a73 = a98 * a108;
  a39 = a97 * a110;
  a73 = a73 + a39;
  a39 = a23 * a101;
  a39 = a25 + a39;
  a73 = a73 - a39;
  a73 = a103 * a73;
  a75 = a75 + a73;
  a111 = a111 + a75;
  a73 = a33 * a26;
  a111 = a111 - a73;
  a73 = a27 + a91;
  a39 = a33 * a33;
  a39 = a39 * a109;
  a73 = a73 - a39;
  a39 = a111 / a73;
  a91 = a31 * a91;
  a59 = a38 * a59;
  a91 = a91 - a59;
  a51 = a31 * a51;
  a37 = a38 * a37;
  a51 = a51 - a37;
  a37 = a51 / a109;
  a59 = a37 * a33;
  a59 = a59 * a109;
  a59 = a91 - a59;
  a59 = a59 / a73;
  a65 = arg[2][2];
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a19 = cd_vif0(a19, a18);
  a11 = a11 - a19;
  a11 = a65 + a11;
  a54 = a31 * a54;
  a83 = a38 * a83;
  a54 = a54 - a83;
  a11 = a11 + a54;
  a101 = a101 * a75;
  a12 = a12 * a99;
  a101 = a101 - a12;
  a11 = a11 + a101;
  a26 = a37 * a26;
  a111 = a59 * a111;
  a26 = a26 + a111;
  a11 = a11 - a26;
  a26 = arg[3][43];
  a91 = a91 * a31;
  a51 = a51 * a38;
  a91 = a91 - a51;
  a91 = a26 + a91;
  a51 = a37 * a37;
  a51 = a51 * a109;
  a109 = a59 * a59;
  a109 = a109 * a73;
  a51 = a51 + a109;
  a91 = a91 - a51;
  a11 = a11 / a91;
  a59 = a59 * a11;
  a39 = a39 - a59;
  a33 = a33 * a39;
  a37 = a37 * a11;
  a33 = a33 + a37;
  a9 = a9 - a33;
  a33 = a4 * a9;
  a33 = a3 + a33;
  a37 = cd_splat(2.0) * a33;
  a37 = a3 + a37;
  a59 = a4 * a3;
  a59 = a0 + a59;
  a91 = a4 * a23;
  a91 = a8 + a91;
  a51 = cd_vcos(a91);
  a109 = a51 * a10;
  a91 = cd_vsin(a91);
  a73 = a91 * a13;
  a109 = a109 - a73;
  a73 = a59 + a109;
  a73 = a73 - a15;
  a73 = a7 * a73;
  a38 = a4 * a25;
  a38 = a17 + a38;
  a31 = a91 * a10;
  a111 = a51 * a13;
  a31 = a31 + a111;
  a111 = a38 + a31;
  a111 = a111 - a20;
  a111 = a16 * a111;
  a73 = a73 + a111;
  a111 = -a73;
  a111 = cd_b2d(a6 < a111);
  a73 = a21 * a73;
  a101 = a4 * a11;
  a101 = a23 + a101;
  a12 = a101 * a31;
  a12 = a33 - a12;
  a12 = a7 * a12;
  a54 = a4 * a39;
  a54 = a25 + a54;
  a83 = a101 * a109;
  a83 = a54 + a83;
  a83 = a16 * a83;
  a12 = a12 + a83;
  a12 = a22 * a12;
  a73 = a73 + a12;
  a73 = -a73;
  a73 = cd_vfmax(a6, a73);
  a12 = a73 * a7;
  a83 = cd_vif0(a111, a12);
  a83 = a5 + a83;
  a83 = a83 + a29;
  a19 = a51 * a30;
  a18 = a91 * a32;
  a19 = a19 - a18;
  a18 = a59 + a19;
  a18 = a18 - a34;
  a24 = a18 * a18;
  a14 = a91 * a30;
  a50 = a51 * a32;
  a14 = a14 + a50;
  a50 = a38 + a14;
  a50 = a50 - a40;
  a113 = a50 * a50;
  a24 = a24 + a113;
  a113 = a24 - a41;
  a113 = a113 - a43;
  a113 = a113 / a44;
  a114 = a36 * a113;
  a114 = a35 + a114;
  a115 = a114 * a18;
  a113 = a113 * a113;
  a113 = a48 - a113;
  a113 = cd_vsqrt(a113);
  a113 = a47 * a113;
  a113 = a36 * a113;
  a116 = a113 * a50;
  a115 = a115 + a116;
  a115 = a115 / a24;
  a116 = a35 * a115;
  a116 = a18 - a116;
  a114 = a114 * a50;
  a113 = a113 * a18;
  a114 = a114 - a113;
  a114 = a114 / a24;
  a24 = a35 * a114;
  a113 = a50 - a24;
  a117 = a113 * a18;
  a118 = a50 * a116;
  a117 = a117 - a118;
  a118 = a116 / a117;
  a119 = a115 * a53;
  a119 = a119 * a28;
  a119 = a119 * a55;
  a120 = a115 * a58;
  a119 = a119 - a120;
  a120 = a116 / a36;
  a121 = cd_splat(2.0) * a120;
  a121 = a121 * a61;
  a121 = a121 * a35;
  a121 = a121 * a62;
  a121 = a121 * a114;
  a122 = a101 * a14;
  a122 = a33 - a122;
  a123 = a118 * a122;
  a124 = a113 / a117;
  a125 = a101 * a19;
  a125 = a54 + a125;
  a126 = a124 * a125;
  a123 = a123 + a126;
  a121 = a121 * a123;
  a18 = a18 / a117;
  a122 = a18 * a122;
  a50 = a50 / a117;
  a125 = a50 * a125;
  a122 = a122 + a125;
  a121 = a121 * a122;
  a119 = a119 - a121;
  a121 = a120 * a61;
  a121 = a121 * a35;
  a121 = a121 * a62;
  a121 = a121 * a114;
  a125 = a122 * a122;
  a121 = a121 * a125;
  a119 = a119 + a121;
  a121 = a120 * a60;
  a117 = a121 * a28;
  a117 = a117 * a62;
  a119 = a119 + a117;
  a117 = a67 * a114;
  a119 = a119 + a117;
  a117 = a68 * a114;
  a119 = a119 + a117;
  a117 = a113 / a36;
  a126 = a69 * a117;
  a119 = a119 + a126;
  a126 = a71 * a117;
  a119 = a119 + a126;
  a126 = a72 * a114;
  a119 = a119 + a126;
  a126 = a115 * a35;
  a127 = a126 * a74;
  a119 = a119 - a127;
  a127 = a123 * a122;
  a127 = -a127;
  a127 = cd_splat(2.0) * a127;
  a128 = a62 * a117;
  a129 = a60 * a128;
  a130 = a127 * a129;
  a130 = a130 * a24;
  a119 = a119 - a130;
  a130 = a129 * a24;
  a130 = a130 * a125;
  a119 = a119 - a130;
  a130 = a120 * a62;
  a131 = a60 * a130;
  a132 = a126 * a125;
  a133 = a131 * a132;
  a119 = a119 - a133;
  a133 = a126 * a127;
  a134 = a131 * a133;
  a119 = a119 - a134;
  a128 = a61 * a128;
  a132 = a128 * a132;
  a119 = a119 - a132;
  a133 = a128 * a133;
  a119 = a119 - a133;
  a133 = a120 * a81;
  a119 = a119 - a133;
  a132 = a82 * a123;
  a119 = a119 + a132;
  a119 = a52 - a119;
  a132 = a118 * a119;
  a121 = a121 * a85;
  a134 = a117 * a86;
  a121 = a121 + a134;
  a134 = a117 * a87;
  a121 = a121 + a134;
  a123 = a123 * a123;
  a134 = a24 * a123;
  a135 = a134 * a129;
  a121 = a121 + a135;
  a130 = a61 * a130;
  a135 = a134 * a130;
  a121 = a121 - a135;
  a135 = a126 * a123;
  a136 = a131 * a135;
  a121 = a121 + a136;
  a136 = a128 * a135;
  a121 = a121 + a136;
  a121 = a121 - a133;
  a122 = a80 * a122;
  a121 = a121 - a122;
  a121 = a84 - a121;
  a122 = a18 * a121;
  a132 = a132 - a122;
  a115 = a115 * a115;
  a122 = a55 * a115;
  a133 = a56 * a122;
  a133 = a63 + a133;
  a122 = a122 * a92;
  a133 = a133 + a122;
  a114 = a114 * a114;
  a122 = a55 * a114;
  a136 = a56 * a122;
  a133 = a133 + a136;
  a122 = a92 * a122;
  a133 = a133 + a122;
  a115 = a115 * a90;
  a133 = a133 + a115;
  a114 = a114 * a90;
  a133 = a133 + a114;
  a129 = a126 * a129;
  a114 = cd_splat(2.0) * a129;
  a133 = a133 - a114;
  a126 = a126 * a130;
  a130 = cd_splat(2.0) * a126;
  a133 = a133 + a130;
  a131 = a24 * a131;
  a130 = cd_splat(2.0) * a131;
  a133 = a133 + a130;
  a24 = a24 * a128;
  a128 = cd_splat(2.0) * a24;
  a133 = a133 + a128;
  a120 = a120 * a120;
  a120 = a120 * a62;
  a128 = a78 * a120;
  a128 = a76 + a128;
  a120 = a120 * a46;
  a128 = a128 + a120;
  a117 = a117 * a117;
  a117 = a62 * a117;
  a120 = a78 * a117;
  a128 = a128 + a120;
  a117 = a46 * a117;
  a128 = a128 + a117;
  a133 = a133 + a128;
  a133 = a133 + a70;
  a117 = a118 * a133;
  a126 = a126 - a129;
  a126 = a126 + a131;
  a126 = a126 + a24;
  a126 = a126 + a128;
  a24 = a18 * a126;
  a117 = a117 - a24;
  a24 = a117 * a118;
  a131 = a118 * a126;
  a128 = a128 + a77;
  a129 = a18 * a128;
  a131 = a131 - a129;
  a129 = a131 * a18;
  a24 = a24 - a129;
  a129 = a116 * a127;
  a120 = a116 * a123;
  a129 = a129 + a120;
  a116 = a116 * a125;
  a129 = a129 + a116;
  a129 = a129 + a135;
  a135 = a101 * a101;
  a116 = a135 * a19;
  a129 = a129 - a116;
  a116 = a24 * a129;
  a117 = a117 * a124;
  a131 = a131 * a50;
  a117 = a117 - a131;
  a127 = a127 * a113;
  a127 = a127 + a134;
  a123 = a113 * a123;
  a127 = a127 + a123;
  a113 = a113 * a125;
  a127 = a127 + a113;
  a135 = a135 * a14;
  a127 = a127 - a135;
  a135 = a117 * a127;
  a116 = a116 + a135;
  a132 = a132 - a116;
  a83 = a83 + a132;
  a116 = a4 * a108;
  a116 = a42 + a116;
  a135 = cd_vcos(a116);
  a113 = a135 * a64;
  a125 = a4 * a110;
  a125 = a79 + a125;
  a125 = a116 + a125;
  a123 = cd_vcos(a125);
  a134 = a123 * a96;
  a131 = a113 + a134;
  a120 = a89 + a131;
  a130 = a51 * a100;
  a114 = a91 * a102;
  a130 = a130 - a114;
  a59 = a59 + a130;
  a120 = a120 - a59;
  a120 = a49 * a120;
  a116 = cd_vsin(a116);
  a59 = a64 * a116;
  a125 = cd_vsin(a125);
  a114 = a96 * a125;
  a115 = a59 + a114;
  a122 = arg[3][28];
  a136 = arg[3][31];
  a137 = a136 * a136;
  a138 = a95 * a95;
  a139 = arg[3][26];
  a138 = a138 * a139;
  a140 = a137 * a138;
  a140 = a122 + a140;
  a141 = arg[3][32];
  a142 = a141 * a141;
  a138 = a138 * a142;
  a140 = a140 + a138;
  a138 = a94 * a94;
  a138 = a139 * a138;
  a143 = a137 * a138;
  a140 = a140 + a143;
  a138 = a142 * a138;
  a140 = a140 + a138;
  a138 = arg[3][41];
  a143 = a140 + a138;
  a144 = arg[3][27];
  a145 = arg[3][29];
  a146 = a145 * a145;
  a147 = arg[3][25];
  a148 = a66 * a66;
  a149 = a147 * a148;
  a150 = a146 * a149;
  a150 = a144 + a150;
  a151 = arg[3][30];
  a152 = a151 * a151;
  a149 = a149 * a152;
  a150 = a150 + a149;
  a149 = a104 * a104;
  a153 = a147 * a149;
  a154 = a146 * a153;
  a150 = a150 + a154;
  a153 = a152 * a153;
  a150 = a150 + a153;
  a153 = a64 * a64;
  a153 = a153 * a139;
  a148 = a148 * a153;
  a150 = a150 + a148;
  a149 = a149 * a153;
  a150 = a150 + a149;
  a149 = a139 * a94;
  a148 = a141 * a149;
  a154 = a88 * a148;
  a155 = cd_splat(2.0) * a154;
  a150 = a150 - a155;
  a155 = a95 * a139;
  a156 = a136 * a155;
  a157 = a88 * a156;
  a158 = cd_splat(2.0) * a157;
  a150 = a150 + a158;
  a155 = a141 * a155;
  a158 = a105 * a155;
  a159 = cd_splat(2.0) * a158;
  a150 = a150 + a159;
  a149 = a136 * a149;
  a159 = a105 * a149;
  a160 = cd_splat(2.0) * a159;
  a150 = a150 + a160;
  a150 = a150 + a140;
  a160 = arg[3][40];
  a150 = a150 + a160;
  a161 = a150 * a143;
  a157 = a157 - a154;
  a157 = a157 + a158;
  a157 = a157 + a159;
  a157 = a157 + a140;
  a140 = a157 * a157;
  a161 = a161 - a140;
  a143 = a143 / a161;
  a140 = arg[1][2];
  a159 = a66 * a151;
  a159 = a159 * a28;
  a159 = a159 * a147;
  a158 = a57 * a147;
  a158 = a145 * a158;
  a66 = a66 * a158;
  a159 = a159 - a66;
  a66 = cd_splat(2.0) * a95;
  a66 = a66 * a136;
  a66 = a66 * a64;
  a66 = a66 * a139;
  a66 = a66 * a104;
  a66 = a66 * a108;
  a66 = a66 * a110;
  a159 = a159 + a66;
  a66 = a95 * a136;
  a66 = a66 * a64;
  a66 = a66 * a139;
  a66 = a66 * a104;
  a154 = a110 * a110;
  a66 = a66 * a154;
  a159 = a159 + a66;
  a66 = a95 * a141;
  a162 = a66 * a28;
  a162 = a162 * a139;
  a159 = a159 + a162;
  a145 = a145 * a28;
  a145 = a145 * a147;
  a162 = a145 * a104;
  a159 = a159 + a162;
  a162 = a151 * a57;
  a162 = a162 * a147;
  a163 = a162 * a104;
  a159 = a159 + a163;
  a163 = a136 * a28;
  a163 = a163 * a139;
  a164 = a163 * a94;
  a159 = a159 + a164;
  a164 = a141 * a57;
  a164 = a164 * a139;
  a165 = a164 * a94;
  a159 = a159 + a165;
  a165 = a28 * a64;
  a165 = a165 * a139;
  a104 = a165 * a104;
  a159 = a159 + a104;
  a57 = a57 * a139;
  a104 = a88 * a57;
  a159 = a159 - a104;
  a104 = a108 * a110;
  a104 = cd_splat(2.0) * a104;
  a166 = a104 * a148;
  a166 = a166 * a105;
  a159 = a159 - a166;
  a166 = a148 * a105;
  a166 = a166 * a154;
  a159 = a159 - a166;
  a154 = a88 * a154;
  a166 = a155 * a154;
  a159 = a159 - a166;
  a104 = a88 * a104;
  a166 = a155 * a104;
  a159 = a159 - a166;
  a154 = a149 * a154;
  a159 = a159 - a154;
  a104 = a149 * a104;
  a159 = a159 - a104;
  a104 = a136 * a57;
  a95 = a95 * a104;
  a159 = a159 - a95;
  a154 = arg[3][38];
  a166 = a154 * a108;
  a159 = a159 + a166;
  a159 = a140 - a159;
  a98 = a98 * a75;
  a107 = a107 * a99;
  a98 = a98 - a107;
  a159 = a159 - a98;
  a143 = a143 * a159;
  a157 = a157 / a161;
  a98 = arg[1][3];
  a107 = a28 * a139;
  a66 = a66 * a107;
  a166 = a136 * a107;
  a167 = a94 * a166;
  a66 = a66 + a167;
  a167 = a141 * a57;
  a94 = a94 * a167;
  a66 = a66 + a94;
  a94 = a108 * a108;
  a105 = a105 * a94;
  a148 = a105 * a148;
  a66 = a66 + a148;
  a105 = a105 * a156;
  a66 = a66 - a105;
  a88 = a88 * a94;
  a155 = a155 * a88;
  a66 = a66 + a155;
  a149 = a149 * a88;
  a66 = a66 + a149;
  a66 = a66 - a95;
  a95 = arg[3][39];
  a149 = a95 * a110;
  a66 = a66 + a149;
  a66 = a98 - a66;
  a97 = a97 * a75;
  a106 = a106 * a99;
  a97 = a97 - a106;
  a66 = a66 - a97;
  a97 = a157 * a66;
  a143 = a143 - a97;
  a97 = a4 * a143;
  a97 = a108 + a97;
  a106 = a115 * a97;
  a150 = a150 / a161;
  a150 = a150 * a66;
  a157 = a157 * a159;
  a150 = a150 - a157;
  a157 = a4 * a150;
  a157 = a110 + a157;
  a159 = a114 * a157;
  a106 = a106 + a159;
  a91 = a91 * a100;
  a51 = a51 * a102;
  a91 = a91 + a51;
  a51 = a101 * a91;
  a51 = a33 - a51;
  a106 = a106 + a51;
  a106 = a103 * a106;
  a120 = a120 - a106;
  a83 = a83 + a120;
  a106 = a27 + a24;
  a51 = a83 / a106;
  a133 = a124 * a133;
  a159 = a50 * a126;
  a133 = a133 - a159;
  a118 = a133 * a118;
  a126 = a124 * a126;
  a128 = a50 * a128;
  a126 = a126 - a128;
  a18 = a126 * a18;
  a118 = a118 - a18;
  a18 = a118 / a106;
  a73 = a73 * a16;
  a128 = cd_vif0(a111, a73);
  a128 = a45 + a128;
  a128 = a128 + a112;
  a119 = a124 * a119;
  a121 = a50 * a121;
  a119 = a119 - a121;
  a129 = a118 * a129;
  a133 = a133 * a124;
  a126 = a126 * a50;
  a133 = a133 - a126;
  a127 = a133 * a127;
  a129 = a129 + a127;
  a119 = a119 - a129;
  a128 = a128 + a119;
  a129 = a93 + a115;
  a38 = a38 + a91;
  a129 = a129 - a38;
  a129 = a49 * a129;
  a38 = a131 * a97;
  a127 = a134 * a157;
  a38 = a38 + a127;
  a127 = a101 * a130;
  a127 = a54 + a127;
  a38 = a38 - a127;
  a38 = a103 * a38;
  a129 = a129 + a38;
  a128 = a128 + a129;
  a38 = a18 * a83;
  a128 = a128 - a38;
  a38 = a27 + a133;
  a127 = a18 * a18;
  a127 = a127 * a106;
  a38 = a38 - a127;
  a127 = a128 / a38;
  a133 = a19 * a133;
  a117 = a14 * a117;
  a133 = a133 - a117;
  a118 = a19 * a118;
  a24 = a14 * a24;
  a118 = a118 - a24;
  a24 = a118 / a106;
  a117 = a24 * a18;
  a117 = a117 * a106;
  a117 = a133 - a117;
  a117 = a117 / a38;
  a109 = a109 * a73;
  a109 = cd_vif0(a111, a109);
  a31 = a31 * a12;
  a111 = cd_vif0(a111, a31);
  a109 = a109 - a111;
  a109 = a65 + a109;
  a119 = a19 * a119;
  a132 = a14 * a132;
  a119 = a119 - a132;
  a109 = a109 + a119;
  a130 = a130 * a129;
  a91 = a91 * a120;
  a130 = a130 - a91;
  a109 = a109 + a130;
  a83 = a24 * a83;
  a128 = a117 * a128;
  a83 = a83 + a128;
  a109 = a109 - a83;
  a133 = a133 * a19;
  a118 = a118 * a14;
  a133 = a133 - a118;
  a133 = a26 + a133;
  a118 = a24 * a24;
  a118 = a118 * a106;
  a106 = a117 * a117;
  a106 = a106 * a38;
  a118 = a118 + a106;
  a133 = a133 - a118;
  a109 = a109 / a133;
  a117 = a117 * a109;
  a127 = a127 - a117;
  a18 = a18 * a127;
  a24 = a24 * a109;
  a18 = a18 + a24;
  a51 = a51 - a18;
  a18 = a4 * a51;
  a18 = a3 + a18;
  a24 = cd_splat(2.0) * a18;
  a37 = a37 + a24;
  a33 = a4 * a33;
  a33 = a0 + a33;
  a24 = a4 * a101;
  a24 = a8 + a24;
  a117 = cd_vcos(a24);
  a133 = a117 * a10;
  a24 = cd_vsin(a24);
  a118 = a24 * a13;
  a133 = a133 - a118;
  a118 = a33 + a133;
  a118 = a118 - a15;
  a118 = a7 * a118;
  a106 = a4 * a54;
  a106 = a17 + a106;
  a38 = a24 * a10;
  a14 = a117 * a13;
  a38 = a38 + a14;
  a14 = a106 + a38;
  a14 = a14 - a20;
  a14 = a16 * a14;
  a118 = a118 + a14;
  a14 = -a118;
  a14 = cd_b2d(a6 < a14);
  a118 = a21 * a118;
  a19 = a4 * a109;
  a19 = a23 + a19;
  a83 = a19 * a38;
  a83 = a18 - a83;
  a83 = a7 * a83;
  a128 = a4 * a127;
  a128 = a25 + a128;
  a130 = a19 * a133;
  a130 = a128 + a130;
  a130 = a16 * a130;
  a83 = a83 + a130;
  a83 = a22 * a83;
  a118 = a118 + a83;
  a118 = -a118;
  a118 = cd_vfmax(a6, a118);
  a83 = a118 * a7;
  a130 = cd_vif0(a14, a83);
  a130 = a5 + a130;
  a130 = a130 + a29;
  a91 = a117 * a30;
  a119 = a24 * a32;
  a91 = a91 - a119;
  a119 = a33 + a91;
  a119 = a119 - a34;
  a132 = a119 * a119;
  a111 = a24 * a30;
  a31 = a117 * a32;
  a111 = a111 + a31;
  a31 = a106 + a111;
  a31 = a31 - a40;
  a12 = a31 * a31;
  a132 = a132 + a12;
  a12 = a132 - a41;
  a12 = a12 - a43;
  a12 = a12 / a44;
  a73 = a36 * a12;
  a73 = a35 + a73;
  a126 = a73 * a119;
  a12 = a12 * a12;
  a12 = a48 - a12;
  a12 = cd_vsqrt(a12);
  a12 = a47 * a12;
  a12 = a36 * a12;
  a50 = a12 * a31;
  a126 = a126 + a50;
  a126 = a126 / a132;
  a50 = a35 * a126;
  a50 = a119 - a50;
  a73 = a73 * a31;
  a12 = a12 * a119;
  a73 = a73 - a12;
  a73 = a73 / a132;
  a132 = a35 * a73;
  a12 = a31 - a132;
  a124 = a12 * a119;
  a121 = a31 * a50;
  a124 = a124 - a121;
  a121 = a50 / a124;
  a159 = a126 * a53;
  a159 = a159 * a28;
  a159 = a159 * a55;
  a66 = a126 * a58;
  a159 = a159 - a66;
  a66 = a50 / a36;
  a161 = cd_splat(2.0) * a66;
  a161 = a161 * a61;
  a161 = a161 * a35;
  a161 = a161 * a62;
  a161 = a161 * a73;
  a99 = a19 * a111;
  a99 = a18 - a99;
  a75 = a121 * a99;
  a149 = a12 / a124;
  a88 = a19 * a91;
  a88 = a128 + a88;
  a155 = a149 * a88;
  a75 = a75 + a155;
  a161 = a161 * a75;
  a119 = a119 / a124;
  a99 = a119 * a99;
  a31 = a31 / a124;
  a88 = a31 * a88;
  a99 = a99 + a88;
  a161 = a161 * a99;
  a159 = a159 - a161;
  a161 = a66 * a61;
  a161 = a161 * a35;
  a161 = a161 * a62;
  a161 = a161 * a73;
  a88 = a99 * a99;
  a161 = a161 * a88;
  a159 = a159 + a161;
  a161 = a66 * a60;
  a124 = a161 * a28;
  a124 = a124 * a62;
  a159 = a159 + a124;
  a124 = a67 * a73;
  a159 = a159 + a124;
  a124 = a68 * a73;
  a159 = a159 + a124;
  a124 = a12 / a36;
  a155 = a69 * a124;
  a159 = a159 + a155;
  a155 = a71 * a124;
  a159 = a159 + a155;
  a155 = a72 * a73;
  a159 = a159 + a155;
  a155 = a126 * a35;
  a94 = a155 * a74;
  a159 = a159 - a94;
  a94 = a75 * a99;
  a94 = -a94;
  a94 = cd_splat(2.0) * a94;
  a105 = a62 * a124;
  a156 = a60 * a105;
  a148 = a94 * a156;
  a148 = a148 * a132;
  a159 = a159 - a148;
  a148 = a156 * a132;
  a148 = a148 * a88;
  a159 = a159 - a148;
  a148 = a66 * a62;
  a168 = a60 * a148;
  a169 = a155 * a88;
  a170 = a168 * a169;
  a159 = a159 - a170;
  a170 = a155 * a94;
  a171 = a168 * a170;
  a159 = a159 - a171;
  a105 = a61 * a105;
  a169 = a105 * a169;
  a159 = a159 - a169;
  a170 = a105 * a170;
  a159 = a159 - a170;
  a170 = a66 * a81;
  a159 = a159 - a170;
  a169 = a82 * a75;
  a159 = a159 + a169;
  a159 = a52 - a159;
  a169 = a121 * a159;
  a161 = a161 * a85;
  a171 = a124 * a86;
  a161 = a161 + a171;
  a171 = a124 * a87;
  a161 = a161 + a171;
  a75 = a75 * a75;
  a171 = a132 * a75;
  a172 = a171 * a156;
  a161 = a161 + a172;
  a148 = a61 * a148;
  a172 = a171 * a148;
  a161 = a161 - a172;
  a172 = a155 * a75;
  a173 = a168 * a172;
  a161 = a161 + a173;
  a173 = a105 * a172;
  a161 = a161 + a173;
  a161 = a161 - a170;
  a99 = a80 * a99;
  a161 = a161 - a99;
  a161 = a84 - a161;
  a99 = a119 * a161;
  a169 = a169 - a99;
  a126 = a126 * a126;
  a99 = a55 * a126;
  a170 = a56 * a99;
  a170 = a63 + a170;
  a99 = a99 * a92;
  a170 = a170 + a99;
  a73 = a73 * a73;
  a99 = a55 * a73;
  a173 = a56 * a99;
  a170 = a170 + a173;
  a99 = a92 * a99;
  a170 = a170 + a99;
  a126 = a126 * a90;
  a170 = a170 + a126;
  a73 = a73 * a90;
  a170 = a170 + a73;
  a156 = a155 * a156;
  a73 = cd_splat(2.0) * a156;
  a170 = a170 - a73;
  a155 = a155 * a148;
  a148 = cd_splat(2.0) * a155;
  a170 = a170 + a148;
  a168 = a132 * a168;
  a148 = cd_splat(2.0) * a168;
  a170 = a170 + a148;
  a132 = a132 * a105;
  a105 = cd_splat(2.0) * a132;
  a170 = a170 + a105;
  a66 = a66 * a66;
  a66 = a66 * a62;
  a105 = a78 * a66;
  a105 = a76 + a105;
  a66 = a66 * a46;
  a105 = a105 + a66;
  a124 = a124 * a124;
  a124 = a62 * a124;
  a66 = a78 * a124;
  a105 = a105 + a66;
  a124 = a46 * a124;
  a105 = a105 + a124;
  a170 = a170 + a105;
  a170 = a170 + a70;
  a124 = a121 * a170;
  a155 = a155 - a156;
  a155 = a155 + a168;
  a155 = a155 + a132;
  a155 = a155 + a105;
  a132 = a119 * a155;
  a124 = a124 - a132;
  a132 = a124 * a121;
  a168 = a121 * a155;
  a105 = a105 + a77;
  a156 = a119 * a105;
  a168 = a168 - a156;
  a156 = a168 * a119;
  a132 = a132 - a156;
  a156 = a50 * a94;
  a66 = a50 * a75;
  a156 = a156 + a66;
  a50 = a50 * a88;
  a156 = a156 + a50;
  a156 = a156 + a172;
  a172 = a19 * a19;
  a50 = a172 * a91;
  a156 = a156 - a50;
  a50 = a132 * a156;
  a124 = a124 * a149;
  a168 = a168 * a31;
  a124 = a124 - a168;
  a94 = a94 * a12;
  a94 = a94 + a171;
  a75 = a12 * a75;
  a94 = a94 + a75;
  a12 = a12 * a88;
  a94 = a94 + a12;
  a172 = a172 * a111;
  a94 = a94 - a172;
  a172 = a124 * a94;
  a50 = a50 + a172;
  a169 = a169 - a50;
  a130 = a130 + a169;
  a50 = a4 * a97;
  a50 = a42 + a50;
  a172 = cd_vcos(a50);
  a12 = a172 * a64;
  a88 = a4 * a157;
  a88 = a79 + a88;
  a88 = a50 + a88;
  a75 = cd_vcos(a88);
  a171 = a75 * a96;
  a168 = a12 + a171;
  a66 = a89 + a168;
  a148 = a117 * a100;
  a73 = a24 * a102;
  a148 = a148 - a73;
  a33 = a33 + a148;
  a66 = a66 - a33;
  a66 = a49 * a66;
  a50 = cd_vsin(a50);
  a33 = a64 * a50;
  a88 = cd_vsin(a88);
  a73 = a96 * a88;
  a126 = a33 + a73;
  a99 = a123 * a123;
  a99 = a99 * a139;
  a173 = a137 * a99;
  a173 = a122 + a173;
  a99 = a99 * a142;
  a173 = a173 + a99;
  a99 = a125 * a125;
  a99 = a139 * a99;
  a174 = a137 * a99;
  a173 = a173 + a174;
  a99 = a142 * a99;
  a173 = a173 + a99;
  a99 = a173 + a138;
  a174 = a135 * a135;
  a175 = a147 * a174;
  a176 = a146 * a175;
  a176 = a144 + a176;
  a175 = a175 * a152;
  a176 = a176 + a175;
  a175 = a116 * a116;
  a177 = a147 * a175;
  a178 = a146 * a177;
  a176 = a176 + a178;
  a177 = a152 * a177;
  a176 = a176 + a177;
  a174 = a174 * a153;
  a176 = a176 + a174;
  a175 = a175 * a153;
  a176 = a176 + a175;
  a175 = a139 * a125;
  a174 = a141 * a175;
  a177 = a113 * a174;
  a178 = cd_splat(2.0) * a177;
  a176 = a176 - a178;
  a178 = a123 * a139;
  a179 = a136 * a178;
  a180 = a113 * a179;
  a181 = cd_splat(2.0) * a180;
  a176 = a176 + a181;
  a178 = a141 * a178;
  a181 = a59 * a178;
  a182 = cd_splat(2.0) * a181;
  a176 = a176 + a182;
  a175 = a136 * a175;
  a182 = a59 * a175;
  a183 = cd_splat(2.0) * a182;
  a176 = a176 + a183;
  a176 = a176 + a173;
  a176 = a176 + a160;
  a183 = a176 * a99;
  a180 = a180 - a177;
  a180 = a180 + a181;
  a180 = a180 + a182;
  a180 = a180 + a173;
  a173 = a180 * a180;
  a183 = a183 - a173;
  a99 = a99 / a183;
  a173 = a135 * a151;
  a173 = a173 * a28;
  a173 = a173 * a147;
  a135 = a135 * a158;
  a173 = a173 - a135;
  a135 = cd_splat(2.0) * a123;
  a135 = a135 * a136;
  a135 = a135 * a64;
  a135 = a135 * a139;
  a135 = a135 * a116;
  a135 = a135 * a97;
  a135 = a135 * a157;
  a173 = a173 + a135;
  a135 = a123 * a136;
  a135 = a135 * a64;
  a135 = a135 * a139;
  a135 = a135 * a116;
  a182 = a157 * a157;
  a135 = a135 * a182;
  a173 = a173 + a135;
  a135 = a123 * a141;
  a181 = a135 * a28;
  a181 = a181 * a139;
  a173 = a173 + a181;
  a181 = a145 * a116;
  a173 = a173 + a181;
  a181 = a162 * a116;
  a173 = a173 + a181;
  a181 = a163 * a125;
  a173 = a173 + a181;
  a181 = a164 * a125;
  a173 = a173 + a181;
  a116 = a165 * a116;
  a173 = a173 + a116;
  a116 = a113 * a57;
  a173 = a173 - a116;
  a116 = a97 * a157;
  a116 = cd_splat(2.0) * a116;
  a181 = a116 * a174;
  a181 = a181 * a59;
  a173 = a173 - a181;
  a181 = a174 * a59;
  a181 = a181 * a182;
  a173 = a173 - a181;
  a182 = a113 * a182;
  a181 = a178 * a182;
  a173 = a173 - a181;
  a116 = a113 * a116;
  a181 = a178 * a116;
  a173 = a173 - a181;
  a182 = a175 * a182;
  a173 = a173 - a182;
  a116 = a175 * a116;
  a173 = a173 - a116;
  a123 = a123 * a104;
  a173 = a173 - a123;
  a116 = a154 * a97;
  a173 = a173 + a116;
  a173 = a140 - a173;
  a131 = a131 * a129;
  a115 = a115 * a120;
  a131 = a131 - a115;
  a173 = a173 - a131;
  a99 = a99 * a173;
  a180 = a180 / a183;
  a135 = a135 * a107;
  a131 = a125 * a166;
  a135 = a135 + a131;
  a125 = a125 * a167;
  a135 = a135 + a125;
  a125 = a97 * a97;
  a59 = a59 * a125;
  a174 = a59 * a174;
  a135 = a135 + a174;
  a59 = a59 * a179;
  a135 = a135 - a59;
  a113 = a113 * a125;
  a178 = a178 * a113;
  a135 = a135 + a178;
  a175 = a175 * a113;
  a135 = a135 + a175;
  a135 = a135 - a123;
  a123 = a95 * a157;
  a135 = a135 + a123;
  a135 = a98 - a135;
  a134 = a134 * a129;
  a114 = a114 * a120;
  a134 = a134 - a114;
  a135 = a135 - a134;
  a134 = a180 * a135;
  a99 = a99 - a134;
  a134 = a4 * a99;
  a134 = a108 + a134;
  a114 = a126 * a134;
  a176 = a176 / a183;
  a176 = a176 * a135;
  a180 = a180 * a173;
  a176 = a176 - a180;
  a4 = a4 * a176;
  a4 = a110 + a4;
  a180 = a73 * a4;
  a114 = a114 + a180;
  a24 = a24 * a100;
  a117 = a117 * a102;
  a24 = a24 + a117;
  a117 = a19 * a24;
  a117 = a18 - a117;
  a114 = a114 + a117;
  a114 = a103 * a114;
  a66 = a66 - a114;
  a130 = a130 + a66;
  a114 = a27 + a132;
  a117 = a130 / a114;
  a170 = a149 * a170;
  a180 = a31 * a155;
  a170 = a170 - a180;
  a121 = a170 * a121;
  a155 = a149 * a155;
  a105 = a31 * a105;
  a155 = a155 - a105;
  a119 = a155 * a119;
  a121 = a121 - a119;
  a119 = a121 / a114;
  a118 = a118 * a16;
  a105 = cd_vif0(a14, a118);
  a105 = a45 + a105;
  a105 = a105 + a112;
  a159 = a149 * a159;
  a161 = a31 * a161;
  a159 = a159 - a161;
  a156 = a121 * a156;
  a170 = a170 * a149;
  a155 = a155 * a31;
  a170 = a170 - a155;
  a94 = a170 * a94;
  a156 = a156 + a94;
  a159 = a159 - a156;
  a105 = a105 + a159;
  a156 = a93 + a126;
  a106 = a106 + a24;
  a156 = a156 - a106;
  a156 = a49 * a156;
  a106 = a168 * a134;
  a94 = a171 * a4;
  a106 = a106 + a94;
  a94 = a19 * a148;
  a94 = a128 + a94;
  a106 = a106 - a94;
  a106 = a103 * a106;
  a156 = a156 + a106;
  a105 = a105 + a156;
  a106 = a119 * a130;
  a105 = a105 - a106;
  a106 = a27 + a170;
  a94 = a119 * a119;
  a94 = a94 * a114;
  a106 = a106 - a94;
  a94 = a105 / a106;
  a170 = a91 * a170;
  a124 = a111 * a124;
  a170 = a170 - a124;
  a121 = a91 * a121;
  a132 = a111 * a132;
  a121 = a121 - a132;
  a132 = a121 / a114;
  a124 = a132 * a119;
  a124 = a124 * a114;
  a124 = a170 - a124;
  a124 = a124 / a106;
  a133 = a133 * a118;
  a133 = cd_vif0(a14, a133);
  a38 = a38 * a83;
  a14 = cd_vif0(a14, a38);
  a133 = a133 - a14;
  a133 = a65 + a133;
  a159 = a91 * a159;
  a169 = a111 * a169;
  a159 = a159 - a169;
  a133 = a133 + a159;
  a148 = a148 * a156;
  a24 = a24 * a66;
  a148 = a148 - a24;
  a133 = a133 + a148;
  a130 = a132 * a130;
  a105 = a124 * a105;
  a130 = a130 + a105;
  a133 = a133 - a130;
  a170 = a170 * a91;
  a121 = a121 * a111;
  a170 = a170 - a121;
  a170 = a26 + a170;
  a121 = a132 * a132;
  a121 = a121 * a114;
  a114 = a124 * a124;
  a114 = a114 * a106;
  a121 = a121 + a114;
  a170 = a170 - a121;
  a133 = a133 / a170;
  a124 = a124 * a133;
  a94 = a94 - a124;
  a119 = a119 * a94;
  a132 = a132 * a133;
  a119 = a119 + a132;
  a117 = a117 - a119;
  a119 = a1 * a117;
  a119 = a3 + a119;
  a37 = a37 + a119;
  a37 = a2 * a37;
  a37 = a0 + a37;
  res[0][0] = a37;
  a54 = cd_splat(2.0) * a54;
  a54 = a25 + a54;
  a37 = cd_splat(2.0) * a128;
  a54 = a54 + a37;
  a37 = a1 * a94;
  a37 = a25 + a37;
  a54 = a54 + a37;
  a54 = a2 * a54;
  a54 = a17 + a54;
  res[0][1] = a54;
  a101 = cd_splat(2.0) * a101;
  a101 = a23 + a101;
  a54 = cd_splat(2.0) * a19;
  a101 = a101 + a54;
  a54 = a1 * a133;
  a54 = a23 + a54;
  a101 = a101 + a54;
  a101 = a2 * a101;
  a101 = a8 + a101;
  res[0][2] = a101;
  a97 = cd_splat(2.0) * a97;
  a97 = a108 + a97;
  a101 = cd_splat(2.0) * a134;
  a97 = a97 + a101;
  a101 = a75 * a75;
  a101 = a101 * a139;
  a132 = a137 * a101;
  a132 = a122 + a132;
  a101 = a101 * a142;
  a132 = a132 + a101;
  a101 = a88 * a88;
  a101 = a139 * a101;
  a124 = a137 * a101;
  a132 = a132 + a124;
  a101 = a142 * a101;
  a132 = a132 + a101;
  a101 = a132 + a138;
  a124 = a172 * a172;
  a170 = a147 * a124;
  a121 = a146 * a170;
  a121 = a144 + a121;
  a170 = a170 * a152;
  a121 = a121 + a170;
  a170 = a50 * a50;
  a114 = a147 * a170;
  a106 = a146 * a114;
  a121 = a121 + a106;
  a114 = a152 * a114;
  a121 = a121 + a114;
  a124 = a124 * a153;
  a121 = a121 + a124;
  a170 = a170 * a153;
  a121 = a121 + a170;
  a170 = a139 * a88;
  a124 = a141 * a170;
  a114 = a12 * a124;
  a106 = cd_splat(2.0) * a114;
  a121 = a121 - a106;
  a106 = a75 * a139;
  a111 = a136 * a106;
  a91 = a12 * a111;
  a130 = cd_splat(2.0) * a91;
  a121 = a121 + a130;
  a106 = a141 * a106;
  a130 = a33 * a106;
  a105 = cd_splat(2.0) * a130;
  a121 = a121 + a105;
  a170 = a136 * a170;
  a105 = a33 * a170;
  a148 = cd_splat(2.0) * a105;
  a121 = a121 + a148;
  a121 = a121 + a132;
  a121 = a121 + a160;
  a148 = a121 * a101;
  a91 = a91 - a114;
  a91 = a91 + a130;
  a91 = a91 + a105;
  a91 = a91 + a132;
  a132 = a91 * a91;
  a148 = a148 - a132;
  a101 = a101 / a148;
  a132 = a172 * a151;
  a132 = a132 * a28;
  a132 = a132 * a147;
  a172 = a172 * a158;
  a132 = a132 - a172;
  a172 = cd_splat(2.0) * a75;
  a172 = a172 * a136;
  a172 = a172 * a64;
  a172 = a172 * a139;
  a172 = a172 * a50;
  a172 = a172 * a134;
  a172 = a172 * a4;
  a132 = a132 + a172;
  a172 = a75 * a136;
  a172 = a172 * a64;
  a172 = a172 * a139;
  a172 = a172 * a50;
  a105 = a4 * a4;
  a172 = a172 * a105;
  a132 = a132 + a172;
  a172 = a75 * a141;
  a130 = a172 * a28;
  a130 = a130 * a139;
  a132 = a132 + a130;
  a130 = a145 * a50;
  a132 = a132 + a130;
  a130 = a162 * a50;
  a132 = a132 + a130;
  a130 = a163 * a88;
  a132 = a132 + a130;
  a130 = a164 * a88;
  a132 = a132 + a130;
  a50 = a165 * a50;
  a132 = a132 + a50;
  a50 = a12 * a57;
  a132 = a132 - a50;
  a50 = a134 * a4;
  a50 = cd_splat(2.0) * a50;
  a130 = a50 * a124;
  a130 = a130 * a33;
  a132 = a132 - a130;
  a130 = a124 * a33;
  a130 = a130 * a105;
  a132 = a132 - a130;
  a105 = a12 * a105;
  a130 = a106 * a105;
  a132 = a132 - a130;
  a50 = a12 * a50;
  a130 = a106 * a50;
  a132 = a132 - a130;
  a105 = a170 * a105;
  a132 = a132 - a105;
  a50 = a170 * a50;
  a132 = a132 - a50;
  a75 = a75 * a104;
  a132 = a132 - a75;
  a50 = a154 * a134;
  a132 = a132 + a50;
  a132 = a140 - a132;
  a168 = a168 * a156;
  a126 = a126 * a66;
  a168 = a168 - a126;
  a132 = a132 - a168;
  a101 = a101 * a132;
  a91 = a91 / a148;
  a172 = a172 * a107;
  a168 = a88 * a166;
  a172 = a172 + a168;
  a88 = a88 * a167;
  a172 = a172 + a88;
  a88 = a134 * a134;
  a33 = a33 * a88;
  a124 = a33 * a124;
  a172 = a172 + a124;
  a33 = a33 * a111;
  a172 = a172 - a33;
  a12 = a12 * a88;
  a106 = a106 * a12;
  a172 = a172 + a106;
  a170 = a170 * a12;
  a172 = a172 + a170;
  a172 = a172 - a75;
  a75 = a95 * a4;
  a172 = a172 + a75;
  a172 = a98 - a172;
  a171 = a171 * a156;
  a73 = a73 * a66;
  a171 = a171 - a73;
  a172 = a172 - a171;
  a171 = a91 * a172;
  a101 = a101 - a171;
  a171 = a1 * a101;
  a171 = a108 + a171;
  a97 = a97 + a171;
  a97 = a2 * a97;
  a97 = a42 + a97;
  res[0][3] = a97;
  a157 = cd_splat(2.0) * a157;
  a157 = a110 + a157;
  a97 = cd_splat(2.0) * a4;
  a157 = a157 + a97;
  a121 = a121 / a148;
  a121 = a121 * a172;
  a91 = a91 * a132;
  a121 = a121 - a91;
  a91 = a1 * a121;
  a91 = a110 + a91;
  a157 = a157 + a91;
  a157 = a2 * a157;
  a157 = a79 + a157;
  res[0][4] = a157;
  a51 = cd_splat(2.0) * a51;
  a9 = a9 + a51;
  a117 = cd_splat(2.0) * a117;
  a9 = a9 + a117;
  a18 = a1 * a18;
  a0 = a0 + a18;
  a19 = a1 * a19;
  a8 = a8 + a19;
  a19 = cd_vcos(a8);
  a18 = a19 * a10;
  a8 = cd_vsin(a8);
  a117 = a8 * a13;
  a18 = a18 - a117;
  a117 = a0 + a18;
  a117 = a117 - a15;
  a117 = a7 * a117;
  a128 = a1 * a128;
  a17 = a17 + a128;
  a10 = a8 * a10;
  a13 = a19 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a117 = a117 + a13;
  a13 = -a117;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a117;
  a117 = a54 * a10;
  a117 = a119 - a117;
  a117 = a7 * a117;
  a20 = a54 * a18;
  a20 = a37 + a20;
  a20 = a16 * a20;
  a117 = a117 + a20;
  a22 = a22 * a117;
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
  a117 = a54 * a30;
  a117 = a119 - a117;
  a20 = a40 * a117;
  a128 = a47 / a41;
  a15 = a54 * a29;
  a15 = a37 + a15;
  a51 = a128 * a15;
  a20 = a20 + a51;
  a22 = a22 * a20;
  a21 = a21 / a41;
  a117 = a21 * a117;
  a32 = a32 / a41;
  a15 = a32 * a15;
  a117 = a117 + a15;
  a22 = a22 * a117;
  a53 = a53 - a22;
  a22 = a58 * a61;
  a22 = a22 * a35;
  a22 = a22 * a62;
  a22 = a22 * a44;
  a15 = a117 * a117;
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
  a74 = a20 * a117;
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
  a41 = a60 * a67;
  a53 = a53 - a41;
  a72 = a61 * a72;
  a68 = a72 * a68;
  a53 = a53 - a68;
  a67 = a72 * a67;
  a53 = a53 - a67;
  a81 = a58 * a81;
  a53 = a53 - a81;
  a82 = a82 * a20;
  a53 = a53 + a82;
  a52 = a52 - a53;
  a53 = a40 * a52;
  a22 = a22 * a85;
  a86 = a36 * a86;
  a22 = a22 + a86;
  a87 = a36 * a87;
  a22 = a22 + a87;
  a20 = a20 * a20;
  a87 = a34 * a20;
  a86 = a87 * a71;
  a22 = a22 + a86;
  a61 = a61 * a69;
  a69 = a87 * a61;
  a22 = a22 - a69;
  a69 = a35 * a20;
  a86 = a60 * a69;
  a22 = a22 + a86;
  a86 = a72 * a69;
  a22 = a22 + a86;
  a22 = a22 - a81;
  a80 = a80 * a117;
  a22 = a22 - a80;
  a84 = a84 - a22;
  a22 = a21 * a84;
  a53 = a53 - a22;
  a43 = a43 * a43;
  a22 = a55 * a43;
  a80 = a56 * a22;
  a63 = a63 + a80;
  a22 = a22 * a92;
  a63 = a63 + a22;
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
  a70 = a40 * a63;
  a35 = a35 - a71;
  a35 = a35 + a60;
  a35 = a35 + a34;
  a35 = a35 + a76;
  a34 = a21 * a35;
  a70 = a70 - a34;
  a34 = a70 * a40;
  a60 = a40 * a35;
  a76 = a76 + a77;
  a77 = a21 * a76;
  a60 = a60 - a77;
  a77 = a60 * a21;
  a34 = a34 - a77;
  a77 = a48 * a74;
  a71 = a48 * a20;
  a77 = a77 + a71;
  a48 = a48 * a15;
  a77 = a77 + a48;
  a77 = a77 + a69;
  a69 = a54 * a54;
  a48 = a69 * a29;
  a77 = a77 - a48;
  a48 = a34 * a77;
  a70 = a70 * a128;
  a60 = a60 * a32;
  a70 = a70 - a60;
  a74 = a74 * a47;
  a74 = a74 + a87;
  a20 = a47 * a20;
  a74 = a74 + a20;
  a47 = a47 * a15;
  a74 = a74 + a47;
  a69 = a69 * a30;
  a74 = a74 - a69;
  a69 = a70 * a74;
  a48 = a48 + a69;
  a53 = a53 - a48;
  a5 = a5 + a53;
  a134 = a1 * a134;
  a42 = a42 + a134;
  a134 = cd_vcos(a42);
  a48 = a134 * a64;
  a1 = a1 * a4;
  a79 = a79 + a1;
  a79 = a42 + a79;
  a1 = cd_vcos(a79);
  a4 = a1 * a96;
  a69 = a48 + a4;
  a89 = a89 + a69;
  a47 = a19 * a100;
  a15 = a8 * a102;
  a47 = a47 - a15;
  a0 = a0 + a47;
  a89 = a89 - a0;
  a89 = a49 * a89;
  a42 = cd_vsin(a42);
  a0 = a64 * a42;
  a79 = cd_vsin(a79);
  a96 = a96 * a79;
  a15 = a0 + a96;
  a20 = a15 * a171;
  a87 = a96 * a91;
  a20 = a20 + a87;
  a8 = a8 * a100;
  a19 = a19 * a102;
  a8 = a8 + a19;
  a19 = a54 * a8;
  a119 = a119 - a19;
  a20 = a20 + a119;
  a20 = a103 * a20;
  a89 = a89 - a20;
  a5 = a5 + a89;
  a20 = a27 + a34;
  a119 = a5 / a20;
  a63 = a128 * a63;
  a19 = a32 * a35;
  a63 = a63 - a19;
  a40 = a63 * a40;
  a35 = a128 * a35;
  a76 = a32 * a76;
  a35 = a35 - a76;
  a21 = a35 * a21;
  a40 = a40 - a21;
  a21 = a40 / a20;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a45 = a45 + a16;
  a45 = a45 + a112;
  a52 = a128 * a52;
  a84 = a32 * a84;
  a52 = a52 - a84;
  a77 = a40 * a77;
  a63 = a63 * a128;
  a35 = a35 * a32;
  a63 = a63 - a35;
  a74 = a63 * a74;
  a77 = a77 + a74;
  a52 = a52 - a77;
  a45 = a45 + a52;
  a93 = a93 + a15;
  a17 = a17 + a8;
  a93 = a93 - a17;
  a49 = a49 * a93;
  a93 = a69 * a171;
  a17 = a4 * a91;
  a93 = a93 + a17;
  a54 = a54 * a47;
  a37 = a37 + a54;
  a93 = a93 - a37;
  a103 = a103 * a93;
  a49 = a49 + a103;
  a45 = a45 + a49;
  a103 = a21 * a5;
  a45 = a45 - a103;
  a27 = a27 + a63;
  a103 = a21 * a21;
  a103 = a103 * a20;
  a27 = a27 - a103;
  a103 = a45 / a27;
  a63 = a29 * a63;
  a70 = a30 * a70;
  a63 = a63 - a70;
  a40 = a29 * a40;
  a34 = a30 * a34;
  a40 = a40 - a34;
  a34 = a40 / a20;
  a70 = a34 * a21;
  a70 = a70 * a20;
  a70 = a63 - a70;
  a70 = a70 / a27;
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
  a8 = a8 * a89;
  a47 = a47 - a8;
  a65 = a65 + a47;
  a5 = a34 * a5;
  a45 = a70 * a45;
  a5 = a5 + a45;
  a65 = a65 - a5;
  a63 = a63 * a29;
  a40 = a40 * a30;
  a63 = a63 - a40;
  a26 = a26 + a63;
  a63 = a34 * a34;
  a63 = a63 * a20;
  a20 = a70 * a70;
  a20 = a20 * a27;
  a63 = a63 + a20;
  a26 = a26 - a63;
  a65 = a65 / a26;
  a70 = a70 * a65;
  a103 = a103 - a70;
  a21 = a21 * a103;
  a34 = a34 * a65;
  a21 = a21 + a34;
  a119 = a119 - a21;
  a9 = a9 + a119;
  a9 = a2 * a9;
  a3 = a3 + a9;
  res[0][5] = a3;
  a127 = cd_splat(2.0) * a127;
  a39 = a39 + a127;
  a94 = cd_splat(2.0) * a94;
  a39 = a39 + a94;
  a39 = a39 + a103;
  a39 = a2 * a39;
  a25 = a25 + a39;
  res[0][6] = a25;
  a109 = cd_splat(2.0) * a109;
  a11 = a11 + a109;
  a133 = cd_splat(2.0) * a133;
  a11 = a11 + a133;
  a11 = a11 + a65;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][7] = a23;
  a99 = cd_splat(2.0) * a99;
  a143 = a143 + a99;
  a101 = cd_splat(2.0) * a101;
  a143 = a143 + a101;
  a101 = a1 * a1;
  a101 = a101 * a139;
  a99 = a137 * a101;
  a122 = a122 + a99;
  a101 = a101 * a142;
  a122 = a122 + a101;
  a101 = a79 * a79;
  a101 = a139 * a101;
  a137 = a137 * a101;
  a122 = a122 + a137;
  a142 = a142 * a101;
  a122 = a122 + a142;
  a138 = a122 + a138;
  a142 = a134 * a134;
  a101 = a147 * a142;
  a137 = a146 * a101;
  a144 = a144 + a137;
  a101 = a101 * a152;
  a144 = a144 + a101;
  a101 = a42 * a42;
  a137 = a147 * a101;
  a146 = a146 * a137;
  a144 = a144 + a146;
  a152 = a152 * a137;
  a144 = a144 + a152;
  a142 = a142 * a153;
  a144 = a144 + a142;
  a101 = a101 * a153;
  a144 = a144 + a101;
  a101 = a139 * a79;
  a153 = a141 * a101;
  a142 = a48 * a153;
  a152 = cd_splat(2.0) * a142;
  a144 = a144 - a152;
  a152 = a1 * a139;
  a137 = a136 * a152;
  a146 = a48 * a137;
  a99 = cd_splat(2.0) * a146;
  a144 = a144 + a99;
  a152 = a141 * a152;
  a99 = a0 * a152;
  a23 = cd_splat(2.0) * a99;
  a144 = a144 + a23;
  a101 = a136 * a101;
  a23 = a0 * a101;
  a11 = cd_splat(2.0) * a23;
  a144 = a144 + a11;
  a144 = a144 + a122;
  a144 = a144 + a160;
  a160 = a144 * a138;
  a146 = a146 - a142;
  a146 = a146 + a99;
  a146 = a146 + a23;
  a146 = a146 + a122;
  a122 = a146 * a146;
  a160 = a160 - a122;
  a138 = a138 / a160;
  a151 = a134 * a151;
  a151 = a151 * a28;
  a151 = a151 * a147;
  a134 = a134 * a158;
  a151 = a151 - a134;
  a134 = cd_splat(2.0) * a1;
  a134 = a134 * a136;
  a134 = a134 * a64;
  a134 = a134 * a139;
  a134 = a134 * a42;
  a134 = a134 * a171;
  a134 = a134 * a91;
  a151 = a151 + a134;
  a136 = a1 * a136;
  a136 = a136 * a64;
  a136 = a136 * a139;
  a136 = a136 * a42;
  a64 = a91 * a91;
  a136 = a136 * a64;
  a151 = a151 + a136;
  a141 = a1 * a141;
  a28 = a141 * a28;
  a28 = a28 * a139;
  a151 = a151 + a28;
  a145 = a145 * a42;
  a151 = a151 + a145;
  a162 = a162 * a42;
  a151 = a151 + a162;
  a163 = a163 * a79;
  a151 = a151 + a163;
  a164 = a164 * a79;
  a151 = a151 + a164;
  a165 = a165 * a42;
  a151 = a151 + a165;
  a57 = a48 * a57;
  a151 = a151 - a57;
  a57 = a171 * a91;
  a57 = cd_splat(2.0) * a57;
  a165 = a57 * a153;
  a165 = a165 * a0;
  a151 = a151 - a165;
  a165 = a153 * a0;
  a165 = a165 * a64;
  a151 = a151 - a165;
  a64 = a48 * a64;
  a165 = a152 * a64;
  a151 = a151 - a165;
  a57 = a48 * a57;
  a165 = a152 * a57;
  a151 = a151 - a165;
  a64 = a101 * a64;
  a151 = a151 - a64;
  a57 = a101 * a57;
  a151 = a151 - a57;
  a1 = a1 * a104;
  a151 = a151 - a1;
  a154 = a154 * a171;
  a151 = a151 + a154;
  a140 = a140 - a151;
  a69 = a69 * a49;
  a15 = a15 * a89;
  a69 = a69 - a15;
  a140 = a140 - a69;
  a138 = a138 * a140;
  a146 = a146 / a160;
  a141 = a141 * a107;
  a166 = a79 * a166;
  a141 = a141 + a166;
  a79 = a79 * a167;
  a141 = a141 + a79;
  a171 = a171 * a171;
  a0 = a0 * a171;
  a153 = a0 * a153;
  a141 = a141 + a153;
  a0 = a0 * a137;
  a141 = a141 - a0;
  a48 = a48 * a171;
  a152 = a152 * a48;
  a141 = a141 + a152;
  a101 = a101 * a48;
  a141 = a141 + a101;
  a141 = a141 - a1;
  a95 = a95 * a91;
  a141 = a141 + a95;
  a98 = a98 - a141;
  a4 = a4 * a49;
  a96 = a96 * a89;
  a4 = a4 - a96;
  a98 = a98 - a4;
  a4 = a146 * a98;
  a138 = a138 - a4;
  a143 = a143 + a138;
  a143 = a2 * a143;
  a108 = a108 + a143;
  res[0][8] = a108;
  a176 = cd_splat(2.0) * a176;
  a150 = a150 + a176;
  a121 = cd_splat(2.0) * a121;
  a150 = a150 + a121;
  a144 = a144 / a160;
  a144 = a144 * a98;
  a146 = a146 * a140;
  a144 = a144 - a146;
  a150 = a150 + a144;
  a2 = a2 * a150;
  a110 = a110 + a2;
  res[0][9] = a110;
}
static void two_arm_bar_RF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51;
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
  a21 = arg[3][44];
  a20 = a20 * a21;
  a22 = arg[3][4];
  a20 = a20 * a22;
  a23 = arg[3][8];
  a24 = arg[3][45];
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
  a37 = a32 * a31;
  a37 = -a37;
  a37 = cd_splat(2.0) * a37;
  a38 = a28 * a8;
  a39 = a26 * a38;
  a40 = a37 * a39;
  a40 = a40 * a9;
  a20 = a20 - a40;
  a40 = a39 * a9;
  a40 = a40 * a35;
  a20 = a20 - a40;
  a40 = a25 * a28;
  a41 = a26 * a40;
  a42 = a7 * a35;
  a43 = a41 * a42;
  a20 = a20 - a43;
  a43 = a7 * a37;
  a44 = a41 * a43;
  a20 = a20 - a44;
  a38 = a27 * a38;
  a42 = a38 * a42;
  a20 = a20 - a42;
  a43 = a38 * a43;
  a20 = a20 - a43;
  a43 = a27 * a36;
  a43 = a25 * a43;
  a20 = a20 - a43;
  a42 = arg[3][17];
  a42 = a42 * a32;
  a20 = a20 + a42;
  a18 = a18 - a20;
  a20 = arg[3][6];
  a23 = a23 * a23;
  a14 = a14 * a14;
  a42 = a22 * a14;
  a44 = a23 * a42;
  a20 = a20 + a44;
  a19 = a19 * a19;
  a42 = a42 * a19;
  a20 = a20 + a42;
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
  a13 = a7 * a39;
  a11 = cd_splat(2.0) * a13;
  a20 = a20 - a11;
  a40 = a27 * a40;
  a11 = a7 * a40;
  a14 = cd_splat(2.0) * a11;
  a20 = a20 + a14;
  a14 = a9 * a41;
  a19 = cd_splat(2.0) * a14;
  a20 = a20 + a19;
  a19 = a9 * a38;
  a22 = cd_splat(2.0) * a19;
  a20 = a20 + a22;
  a22 = arg[3][7];
  a23 = a27 * a27;
  a25 = a25 * a25;
  a25 = a25 * a28;
  a42 = a23 * a25;
  a22 = a22 + a42;
  a42 = a26 * a26;
  a25 = a25 * a42;
  a22 = a22 + a25;
  a25 = a8 * a8;
  a25 = a28 * a25;
  a23 = a23 * a25;
  a22 = a22 + a23;
  a42 = a42 * a25;
  a22 = a22 + a42;
  a20 = a20 + a22;
  a42 = arg[3][19];
  a20 = a20 + a42;
  a42 = arg[2][0];
  a25 = cd_splat(0.0);
  a23 = arg[4][0];
  a44 = arg[4][4];
  a45 = a2 * a44;
  a46 = arg[4][5];
  a47 = a1 * a46;
  a45 = a45 - a47;
  a47 = a0 + a45;
  a48 = arg[4][2];
  a47 = a47 - a48;
  a47 = a23 * a47;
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
  a46 = cd_b2d(a25 < a46);
  a49 = arg[4][6];
  a49 = a49 * a47;
  a47 = arg[4][7];
  a50 = a30 * a44;
  a50 = a29 - a50;
  a50 = a23 * a50;
  a51 = a30 * a45;
  a51 = a34 + a51;
  a51 = a48 * a51;
  a50 = a50 + a51;
  a47 = a47 * a50;
  a49 = a49 + a47;
  a49 = -a49;
  a25 = cd_vfmax(a25, a49);
  a23 = a25 * a23;
  a49 = cd_vif0(a46, a23);
  a42 = a42 + a49;
  a49 = arg[3][42];
  a47 = a49 * a21;
  a42 = a42 + a47;
  a47 = a17 * a18;
  a50 = arg[1][1];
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
  a39 = a9 * a39;
  a12 = a12 + a39;
  a40 = a9 * a40;
  a12 = a12 - a40;
  a7 = a7 * a32;
  a41 = a41 * a7;
  a12 = a12 + a41;
  a38 = a38 * a7;
  a12 = a12 + a38;
  a12 = a12 - a43;
  a43 = arg[3][18];
  a43 = a43 * a31;
  a12 = a12 - a43;
  a50 = a50 - a12;
  a12 = a6 * a50;
  a47 = a47 - a12;
  a12 = a17 * a20;
  a11 = a11 - a13;
  a11 = a11 + a14;
  a11 = a11 + a19;
  a11 = a11 + a22;
  a19 = a6 * a11;
  a12 = a12 - a19;
  a19 = a12 * a17;
  a14 = a17 * a11;
  a13 = arg[3][20];
  a22 = a22 + a13;
  a13 = a6 * a22;
  a14 = a14 - a13;
  a13 = a14 * a6;
  a19 = a19 - a13;
  a13 = a16 * a37;
  a43 = a16 * a32;
  a13 = a13 + a43;
  a16 = a16 * a35;
  a13 = a13 + a16;
  a13 = a13 + a7;
  a7 = a30 * a30;
  a16 = a7 * a4;
  a43 = a13 - a16;
  a31 = a19 * a43;
  a12 = a12 * a33;
  a14 = a14 * a5;
  a12 = a12 - a14;
  a37 = a37 * a15;
  a37 = a37 + a9;
  a32 = a15 * a32;
  a37 = a37 + a32;
  a15 = a15 * a35;
  a37 = a37 + a15;
  a7 = a7 * a3;
  a15 = a37 - a7;
  a35 = a12 * a15;
  a31 = a31 + a35;
  a47 = a47 - a31;
  a42 = a42 + a47;
  a31 = arg[3][35];
  a35 = arg[3][21];
  a32 = arg[0][3];
  a9 = cd_vcos(a32);
  a14 = arg[3][23];
  a9 = a9 * a14;
  a38 = arg[0][4];
  a38 = a32 + a38;
  a41 = cd_vcos(a38);
  a40 = arg[3][24];
  a41 = a41 * a40;
  a9 = a9 + a41;
  a35 = a35 + a9;
  a39 = arg[3][33];
  a8 = a2 * a39;
  a26 = arg[3][34];
  a36 = a1 * a26;
  a8 = a8 - a36;
  a0 = a0 + a8;
  a35 = a35 - a0;
  a35 = a31 * a35;
  a0 = arg[3][36];
  a32 = cd_vsin(a32);
  a14 = a14 * a32;
  a38 = cd_vsin(a38);
  a40 = a40 * a38;
  a14 = a14 + a40;
  a38 = arg[0][8];
  a32 = a14 * a38;
  a36 = arg[0][9];
  a40 = a40 * a36;
  a32 = a32 + a40;
  a1 = a1 * a39;
  a2 = a2 * a26;
  a1 = a1 + a2;
  a2 = a30 * a1;
  a29 = a29 - a2;
  a32 = a32 + a29;
  a32 = a0 * a32;
  a35 = a35 - a32;
  a42 = a42 + a35;
  a32 = a49 + a19;
  a29 = a42 / a32;
  a2 = a33 * a20;
  a26 = a5 * a11;
  a2 = a2 - a26;
  a26 = a2 * a17;
  a39 = a33 * a11;
  a40 = a5 * a22;
  a39 = a39 - a40;
  a40 = a39 * a6;
  a26 = a26 - a40;
  a40 = a26 / a32;
  a27 = arg[2][1];
  a25 = a25 * a48;
  a48 = cd_vif0(a46, a25);
  a27 = a27 + a48;
  a24 = a49 * a24;
  a27 = a27 + a24;
  a24 = a33 * a18;
  a48 = a5 * a50;
  a24 = a24 - a48;
  a43 = a26 * a43;
  a2 = a2 * a33;
  a39 = a39 * a5;
  a2 = a2 - a39;
  a15 = a2 * a15;
  a43 = a43 + a15;
  a24 = a24 - a43;
  a27 = a27 + a24;
  a43 = arg[3][22];
  a43 = a43 + a14;
  a10 = a10 + a1;
  a43 = a43 - a10;
  a31 = a31 * a43;
  a9 = a9 * a38;
  a41 = a41 * a36;
  a9 = a9 + a41;
  a30 = a30 * a8;
  a34 = a34 + a30;
  a9 = a9 - a34;
  a0 = a0 * a9;
  a31 = a31 + a0;
  a27 = a27 + a31;
  a0 = a40 * a42;
  a27 = a27 - a0;
  a49 = a49 + a2;
  a0 = a40 * a40;
  a0 = a0 * a32;
  a49 = a49 - a0;
  a0 = a27 / a49;
  a2 = a4 * a2;
  a12 = a3 * a12;
  a2 = a2 - a12;
  a26 = a4 * a26;
  a19 = a3 * a19;
  a26 = a26 - a19;
  a19 = a26 / a32;
  a12 = a19 * a40;
  a12 = a12 * a32;
  a12 = a2 - a12;
  a12 = a12 / a49;
  a9 = arg[2][2];
  a45 = a45 * a25;
  a45 = cd_vif0(a46, a45);
  a44 = a44 * a23;
  a46 = cd_vif0(a46, a44);
  a45 = a45 - a46;
  a9 = a9 + a45;
  a24 = a4 * a24;
  a47 = a3 * a47;
  a24 = a24 - a47;
  a9 = a9 + a24;
  a8 = a8 * a31;
  a1 = a1 * a35;
  a8 = a8 - a1;
  a9 = a9 + a8;
  a42 = a19 * a42;
  a27 = a12 * a27;
  a42 = a42 + a27;
  a9 = a9 - a42;
  a42 = arg[3][43];
  a2 = a2 * a4;
  a26 = a26 * a3;
  a2 = a2 - a26;
  a42 = a42 + a2;
  a2 = a19 * a19;
  a2 = a2 * a32;
  a32 = a12 * a12;
  a32 = a32 * a49;
  a2 = a2 + a32;
  a42 = a42 - a2;
  a9 = a9 / a42;
  a12 = a12 * a9;
  a0 = a0 - a12;
  a40 = a40 * a0;
  a19 = a19 * a9;
  a40 = a40 + a19;
  a29 = a29 - a40;
  a3 = a3 * a9;
  a29 = a29 - a3;
  a29 = a29 - a16;
  a29 = a29 + a13;
  a13 = a17 * a29;
  a4 = a4 * a9;
  a0 = a0 + a4;
  a0 = a0 - a7;
  a0 = a0 + a37;
  a37 = a33 * a0;
  a13 = a13 + a37;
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
  a50 = a50 - a11;
  a6 = a6 * a50;
  a17 = a17 - a6;
  res[0][0] = a17;
  a33 = a33 * a18;
  a5 = a5 * a50;
  a33 = a33 - a5;
  res[0][1] = a33;
  res[0][2] = a35;
  res[0][3] = a31;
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
  cdv a112, a113, a114, a115, a116, a117, a118, a119, a120, a121, a122, a123;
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
  a36 = arg[4][44];
  a37 = a35 * a36;
  a38 = arg[4][4];
  a37 = a37 * a38;
  a39 = arg[4][8];
  a40 = arg[4][45];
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
  a52 = a29 * a28;
  a53 = -a52;
  a53 = cd_splat(2.0) * a53;
  a54 = a46 * a50;
  a55 = a44 * a54;
  a56 = a53 * a55;
  a56 = a56 * a23;
  a37 = a37 - a56;
  a56 = a55 * a23;
  a56 = a56 * a47;
  a37 = a37 - a56;
  a56 = a43 * a46;
  a57 = a44 * a56;
  a58 = a49 * a47;
  a59 = a57 * a58;
  a37 = a37 - a59;
  a59 = a49 * a53;
  a60 = a57 * a59;
  a37 = a37 - a60;
  a54 = a45 * a54;
  a58 = a54 * a58;
  a37 = a37 - a58;
  a59 = a54 * a59;
  a37 = a37 - a59;
  a59 = a45 * a51;
  a58 = a43 * a59;
  a37 = a37 - a58;
  a60 = arg[4][17];
  a60 = a60 * a29;
  a37 = a37 + a60;
  a33 = a33 - a37;
  a37 = arg[4][6];
  a60 = a39 * a39;
  a61 = a18 * a18;
  a62 = a38 * a61;
  a63 = a60 * a62;
  a64 = a37 + a63;
  a65 = a34 * a34;
  a62 = a62 * a65;
  a64 = a64 + a62;
  a66 = a19 * a19;
  a67 = a38 * a66;
  a60 = a60 * a67;
  a64 = a64 + a60;
  a65 = a65 * a67;
  a64 = a64 + a65;
  a16 = a16 * a46;
  a61 = a61 * a16;
  a64 = a64 + a61;
  a66 = a66 * a16;
  a64 = a64 + a66;
  a16 = a49 * a55;
  a67 = cd_splat(2.0) * a16;
  a64 = a64 - a67;
  a56 = a45 * a56;
  a67 = a49 * a56;
  a68 = cd_splat(2.0) * a67;
  a64 = a64 + a68;
  a68 = a23 * a57;
  a69 = cd_splat(2.0) * a68;
  a64 = a64 + a69;
  a69 = a23 * a54;
  a70 = cd_splat(2.0) * a69;
  a64 = a64 + a70;
  a70 = arg[4][7];
  a71 = a45 * a45;
  a72 = a43 * a43;
  a72 = a72 * a46;
  a73 = a71 * a72;
  a74 = a70 + a73;
  a75 = a44 * a44;
  a72 = a72 * a75;
  a74 = a74 + a72;
  a76 = a50 * a50;
  a76 = a46 * a76;
  a71 = a71 * a76;
  a74 = a74 + a71;
  a75 = a75 * a76;
  a74 = a74 + a75;
  a64 = a64 + a74;
  a76 = arg[4][19];
  a64 = a64 + a76;
  a77 = arg[3][0];
  a78 = cd_splat(0.0);
  a79 = arg[5][0];
  a80 = arg[5][4];
  a81 = a4 * a80;
  a82 = arg[5][5];
  a83 = a7 * a82;
  a81 = a81 - a83;
  a83 = a2 + a81;
  a84 = arg[5][2];
  a84 = a83 - a84;
  a84 = a79 * a84;
  a85 = arg[5][1];
  a80 = a7 * a80;
  a82 = a4 * a82;
  a80 = a80 + a82;
  a82 = a13 + a80;
  a86 = arg[5][3];
  a86 = a82 - a86;
  a86 = a85 * a86;
  a84 = a84 + a86;
  a86 = -a84;
  a87 = cd_b2d(a78 < a86);
  a88 = arg[5][6];
  a88 = a88 * a84;
  a84 = arg[5][7];
  a89 = a27 * a80;
  a89 = a26 - a89;
  a89 = a79 * a89;
  a90 = a27 * a81;
  a90 = a31 + a90;
  a90 = a85 * a90;
  a89 = a89 + a90;
  a84 = a84 * a89;
  a88 = a88 + a84;
  a88 = -a88;
  a88 = cd_vfmax(a78, a88);
  a79 = a88 * a79;
  a84 = cd_vif0(a87, a79);
  a77 = a77 + a84;
  a89 = arg[4][42];
  a90 = a89 * a36;
  a77 = a77 + a90;
  a90 = a25 * a33;
  a91 = arg[2][1];
  a92 = a36 * a46;
  a48 = a48 * a92;
  a45 = a45 * a92;
  a93 = a50 * a45;
  a48 = a48 + a93;
  a93 = a44 * a51;
  a94 = a50 * a93;
  a48 = a48 + a94;
  a29 = a29 * a29;
  a94 = a23 * a29;
  a95 = a94 * a55;
  a48 = a48 + a95;
  a95 = a94 * a56;
  a48 = a48 - a95;
  a95 = a49 * a29;
  a96 = a57 * a95;
  a48 = a48 + a96;
  a96 = a54 * a95;
  a48 = a48 + a96;
  a48 = a48 - a58;
  a58 = arg[4][18];
  a58 = a58 * a28;
  a48 = a48 - a58;
  a91 = a91 - a48;
  a48 = a11 * a91;
  a90 = a90 - a48;
  a48 = a25 * a64;
  a58 = a67 - a16;
  a58 = a58 + a68;
  a58 = a58 + a69;
  a58 = a58 + a74;
  a28 = a11 * a58;
  a48 = a48 - a28;
  a28 = a48 * a25;
  a96 = a25 * a58;
  a97 = arg[4][20];
  a74 = a74 + a97;
  a98 = a11 * a74;
  a96 = a96 - a98;
  a98 = a96 * a11;
  a28 = a28 - a98;
  a98 = a3 * a53;
  a99 = a3 * a29;
  a98 = a98 + a99;
  a3 = a3 * a47;
  a98 = a98 + a3;
  a98 = a98 + a95;
  a3 = a27 * a27;
  a99 = a3 * a6;
  a100 = a98 - a99;
  a101 = a28 * a100;
  a48 = a48 * a30;
  a96 = a96 * a15;
  a48 = a48 - a96;
  a53 = a53 * a22;
  a53 = a53 + a94;
  a96 = a22 * a29;
  a53 = a53 + a96;
  a22 = a22 * a47;
  a53 = a53 + a22;
  a22 = a3 * a5;
  a96 = a53 - a22;
  a102 = a48 * a96;
  a101 = a101 + a102;
  a90 = a90 - a101;
  a77 = a77 + a90;
  a101 = arg[4][35];
  a102 = arg[4][21];
  a103 = cd_vcos(a21);
  a104 = arg[4][23];
  a105 = a103 * a104;
  a17 = a21 + a17;
  a106 = cd_vcos(a17);
  a107 = arg[4][24];
  a108 = a106 * a107;
  a109 = a105 + a108;
  a110 = a102 + a109;
  a111 = arg[4][33];
  a112 = a4 * a111;
  a113 = arg[4][34];
  a114 = a7 * a113;
  a112 = a112 - a114;
  a114 = a2 + a112;
  a114 = a110 - a114;
  a115 = a101 * a114;
  a116 = arg[4][36];
  a21 = cd_vsin(a21);
  a117 = a104 * a21;
  a17 = cd_vsin(a17);
  a107 = a107 * a17;
  a118 = a117 + a107;
  a119 = a118 * a32;
  a107 = a107 * a24;
  a119 = a119 + a107;
  a7 = a7 * a111;
  a4 = a4 * a113;
  a7 = a7 + a4;
  a4 = a27 * a7;
  a4 = a26 - a4;
  a119 = a119 + a4;
  a119 = a116 * a119;
  a115 = a115 - a119;
  a77 = a77 + a115;
  a119 = a89 + a28;
  a4 = a77 / a119;
  a113 = a30 * a64;
  a111 = a15 * a58;
  a113 = a113 - a111;
  a111 = a113 * a25;
  a107 = a30 * a58;
  a120 = a15 * a74;
  a107 = a107 - a120;
  a120 = a107 * a11;
  a111 = a111 - a120;
  a120 = a111 / a119;
  a121 = arg[3][1];
  a88 = a88 * a85;
  a85 = cd_vif0(a87, a88);
  a121 = a121 + a85;
  a122 = a89 * a40;
  a121 = a121 + a122;
  a122 = a30 * a33;
  a123 = a15 * a91;
  a122 = a122 - a123;
  a100 = a111 * a100;
  a113 = a113 * a30;
  a107 = a107 * a15;
  a113 = a113 - a107;
  a96 = a113 * a96;
  a100 = a100 + a96;
  a122 = a122 - a100;
  a121 = a121 + a122;
  a100 = arg[4][22];
  a118 = a100 + a118;
  a96 = a13 + a7;
  a96 = a118 - a96;
  a107 = a101 * a96;
  a109 = a109 * a32;
  a108 = a108 * a24;
  a109 = a109 + a108;
  a27 = a27 * a112;
  a27 = a31 + a27;
  a109 = a109 - a27;
  a116 = a116 * a109;
  a107 = a107 + a116;
  a121 = a121 + a107;
  a116 = a120 * a77;
  a121 = a121 - a116;
  a116 = a89 + a113;
  a109 = a120 * a120;
  a109 = a109 * a119;
  a116 = a116 - a109;
  a109 = a121 / a116;
  a113 = a6 * a113;
  a48 = a5 * a48;
  a113 = a113 - a48;
  a111 = a6 * a111;
  a28 = a5 * a28;
  a111 = a111 - a28;
  a28 = a111 / a119;
  a48 = a28 * a120;
  a48 = a48 * a119;
  a48 = a113 - a48;
  a48 = a48 / a116;
  a27 = arg[3][2];
  a81 = a81 * a88;
  a81 = cd_vif0(a87, a81);
  a80 = a80 * a79;
  a87 = cd_vif0(a87, a80);
  a81 = a81 - a87;
  a27 = a27 + a81;
  a122 = a6 * a122;
  a90 = a5 * a90;
  a122 = a122 - a90;
  a27 = a27 + a122;
  a122 = a112 * a107;
  a90 = a7 * a115;
  a122 = a122 - a90;
  a27 = a27 + a122;
  a77 = a28 * a77;
  a121 = a48 * a121;
  a77 = a77 + a121;
  a27 = a27 - a77;
  a77 = arg[4][43];
  a113 = a113 * a6;
  a111 = a111 * a5;
  a113 = a113 - a111;
  a113 = a77 + a113;
  a111 = a28 * a28;
  a111 = a111 * a119;
  a119 = a48 * a48;
  a119 = a119 * a116;
  a111 = a111 + a119;
  a113 = a113 - a111;
  a27 = a27 / a113;
  a48 = a48 * a27;
  a109 = a109 - a48;
  a120 = a120 * a109;
  a28 = a28 * a27;
  a120 = a120 + a28;
  a4 = a4 - a120;
  a120 = a5 * a27;
  a4 = a4 - a120;
  a4 = a4 - a99;
  a4 = a4 + a98;
  a98 = a25 * a4;
  a27 = a6 * a27;
  a109 = a109 + a27;
  a109 = a109 - a22;
  a109 = a109 + a53;
  a53 = a30 * a109;
  a98 = a98 + a53;
  a64 = a64 * a98;
  a4 = a11 * a4;
  a109 = a15 * a109;
  a4 = a4 + a109;
  a109 = a58 * a4;
  a64 = a64 - a109;
  a33 = a33 - a64;
  a25 = a25 * a33;
  a58 = a58 * a98;
  a74 = a74 * a4;
  a58 = a58 - a74;
  a91 = a91 - a58;
  a11 = a11 * a91;
  a25 = a25 - a11;
  res[0][14] = a25;
  a30 = a30 * a33;
  a15 = a15 * a91;
  a30 = a30 - a15;
  res[0][15] = a30;
  res[0][16] = a115;
  res[0][17] = a107;
  a112 = a112 - a6;
  a6 = a112 * a112;
  a7 = a7 - a5;
  a5 = a7 * a7;
  a6 = a6 + a5;
  a6 = cd_vsqrt(a6);
  a112 = a112 / a6;
  a5 = a112 * a112;
  a7 = a7 / a6;
  a6 = a7 * a7;
  a15 = a5 + a6;
  a15 = a15 + a5;
  a15 = a15 + a6;
  a112 = a112 / a15;
  a115 = a112 * a115;
  a112 = a112 * a25;
  a7 = a7 / a15;
  a30 = a7 * a30;
  a112 = a112 + a30;
  a115 = a115 - a112;
  a7 = a7 * a107;
  a115 = a115 + a7;
  res[0][18] = a115;
  a115 = cd_splat(0.5);
  a7 = a115 * a89;
  a26 = a26 * a26;
  a31 = a31 * a31;
  a26 = a26 + a31;
  a7 = a7 * a26;
  a77 = a115 * a77;
  a77 = a77 * a3;
  a7 = a7 + a77;
  a2 = a36 * a2;
  a13 = a40 * a13;
  a2 = a2 + a13;
  a89 = a89 * a2;
  a7 = a7 - a89;
  a89 = a115 * a29;
  a37 = a37 * a89;
  a2 = a70 * a89;
  a37 = a37 + a2;
  a2 = a115 * a47;
  a13 = a70 * a2;
  a37 = a37 + a13;
  a70 = a70 * a52;
  a37 = a37 - a70;
  a57 = a94 * a57;
  a37 = a37 + a57;
  a94 = a94 * a54;
  a37 = a37 + a94;
  a63 = a63 * a89;
  a37 = a37 + a63;
  a62 = a62 * a89;
  a37 = a37 + a62;
  a60 = a60 * a89;
  a37 = a37 + a60;
  a65 = a65 * a89;
  a37 = a37 + a65;
  a61 = a61 * a89;
  a37 = a37 + a61;
  a66 = a66 * a89;
  a37 = a37 + a66;
  a55 = a55 * a95;
  a37 = a37 - a55;
  a16 = a16 * a52;
  a37 = a37 + a16;
  a56 = a56 * a95;
  a37 = a37 + a56;
  a67 = a67 * a52;
  a37 = a37 - a67;
  a68 = a68 * a52;
  a37 = a37 - a68;
  a69 = a69 * a52;
  a37 = a37 - a69;
  a69 = a73 * a89;
  a37 = a37 + a69;
  a69 = a73 * a2;
  a37 = a37 + a69;
  a73 = a73 * a52;
  a37 = a37 - a73;
  a73 = a72 * a89;
  a37 = a37 + a73;
  a73 = a72 * a2;
  a37 = a37 + a73;
  a72 = a72 * a52;
  a37 = a37 - a72;
  a72 = a71 * a89;
  a37 = a37 + a72;
  a72 = a71 * a2;
  a37 = a37 + a72;
  a71 = a71 * a52;
  a37 = a37 - a71;
  a89 = a75 * a89;
  a37 = a37 + a89;
  a2 = a75 * a2;
  a37 = a37 + a2;
  a75 = a75 * a52;
  a37 = a37 - a75;
  a76 = a76 * a29;
  a97 = a97 * a47;
  a76 = a76 + a97;
  a76 = a115 * a76;
  a37 = a37 + a76;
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
  a43 = a43 * a93;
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
  a50 = a50 * a59;
  a34 = a34 - a50;
  a49 = a49 * a92;
  a34 = a34 - a49;
  a23 = a23 * a51;
  a34 = a34 - a23;
  a7 = a7 + a34;
  a34 = arg[4][27];
  a23 = a32 * a32;
  a51 = a115 * a23;
  a34 = a34 * a51;
  a49 = arg[4][28];
  a92 = a49 * a51;
  a34 = a34 + a92;
  a92 = a24 * a24;
  a50 = a115 * a92;
  a59 = a49 * a50;
  a34 = a34 + a59;
  a32 = a32 * a24;
  a49 = a49 * a32;
  a34 = a34 + a49;
  a49 = a117 * a23;
  a24 = arg[4][32];
  a59 = arg[4][26];
  a19 = a106 * a59;
  a42 = a24 * a19;
  a46 = a49 * a42;
  a34 = a34 + a46;
  a46 = arg[4][31];
  a18 = a59 * a17;
  a44 = a46 * a18;
  a49 = a49 * a44;
  a34 = a34 + a49;
  a49 = arg[4][29];
  a38 = a49 * a49;
  a43 = arg[4][25];
  a93 = a103 * a103;
  a45 = a43 * a93;
  a35 = a38 * a45;
  a35 = a35 * a51;
  a34 = a34 + a35;
  a35 = arg[4][30];
  a41 = a35 * a35;
  a45 = a45 * a41;
  a45 = a45 * a51;
  a34 = a34 + a45;
  a45 = a21 * a21;
  a39 = a43 * a45;
  a38 = a38 * a39;
  a38 = a38 * a51;
  a34 = a34 + a38;
  a41 = a41 * a39;
  a41 = a41 * a51;
  a34 = a34 + a41;
  a104 = a104 * a104;
  a104 = a104 * a59;
  a93 = a93 * a104;
  a93 = a93 * a51;
  a34 = a34 + a93;
  a45 = a45 * a104;
  a45 = a45 * a51;
  a34 = a34 + a45;
  a18 = a24 * a18;
  a45 = a105 * a23;
  a104 = a18 * a45;
  a34 = a34 - a104;
  a18 = a105 * a18;
  a18 = a18 * a32;
  a34 = a34 - a18;
  a19 = a46 * a19;
  a45 = a19 * a45;
  a34 = a34 + a45;
  a19 = a105 * a19;
  a19 = a19 * a32;
  a34 = a34 + a19;
  a42 = a117 * a42;
  a42 = a42 * a32;
  a34 = a34 + a42;
  a44 = a117 * a44;
  a44 = a44 * a32;
  a34 = a34 + a44;
  a44 = a46 * a46;
  a42 = a106 * a106;
  a42 = a42 * a59;
  a19 = a44 * a42;
  a45 = a19 * a51;
  a34 = a34 + a45;
  a45 = a19 * a50;
  a34 = a34 + a45;
  a19 = a19 * a32;
  a34 = a34 + a19;
  a19 = a24 * a24;
  a42 = a42 * a19;
  a45 = a42 * a51;
  a34 = a34 + a45;
  a45 = a42 * a50;
  a34 = a34 + a45;
  a42 = a42 * a32;
  a34 = a34 + a42;
  a42 = a17 * a17;
  a42 = a59 * a42;
  a44 = a44 * a42;
  a45 = a44 * a51;
  a34 = a34 + a45;
  a45 = a44 * a50;
  a34 = a34 + a45;
  a44 = a44 * a32;
  a34 = a34 + a44;
  a19 = a19 * a42;
  a51 = a19 * a51;
  a34 = a34 + a51;
  a50 = a19 * a50;
  a34 = a34 + a50;
  a19 = a19 * a32;
  a34 = a34 + a19;
  a19 = arg[4][40];
  a19 = a19 * a23;
  a23 = arg[4][41];
  a23 = a23 * a92;
  a19 = a19 + a23;
  a19 = a115 * a19;
  a34 = a34 + a19;
  a7 = a7 + a34;
  a34 = a35 * a36;
  a34 = a34 * a43;
  a34 = a34 * a21;
  a19 = a103 * a49;
  a19 = a19 * a36;
  a19 = a19 * a43;
  a103 = a103 * a35;
  a35 = a40 * a43;
  a103 = a103 * a35;
  a19 = a19 + a103;
  a103 = a36 * a59;
  a23 = a46 * a103;
  a23 = a106 * a23;
  a19 = a19 + a23;
  a23 = a40 * a59;
  a92 = a24 * a23;
  a106 = a106 * a92;
  a19 = a19 + a106;
  a34 = a34 - a19;
  a24 = a24 * a36;
  a24 = a24 * a59;
  a24 = a24 * a17;
  a34 = a34 + a24;
  a102 = a102 * a36;
  a36 = a43 * a102;
  a34 = a34 - a36;
  a100 = a100 * a40;
  a43 = a43 * a100;
  a34 = a34 - a43;
  a102 = a59 * a102;
  a34 = a34 - a102;
  a59 = a59 * a100;
  a34 = a34 - a59;
  a49 = a49 * a35;
  a21 = a21 * a49;
  a34 = a34 - a21;
  a46 = a46 * a23;
  a17 = a17 * a46;
  a34 = a34 - a17;
  a105 = a105 * a103;
  a34 = a34 - a105;
  a117 = a117 * a23;
  a34 = a34 - a117;
  a7 = a7 + a34;
  a115 = a115 * a101;
  a114 = a114 * a114;
  a96 = a96 * a96;
  a114 = a114 + a96;
  a115 = a115 * a114;
  a7 = a7 + a115;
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
  a78 = cd_vfmax(a78, a10);
  res[0][20] = a78;
  res[0][21] = a9;
  res[0][22] = a8;
  res[0][23] = a110;
  res[0][24] = a118;
  res[0][25] = a84;
  res[0][26] = a85;
  res[0][27] = a83;
  res[0][28] = a82;
  res[0][29] = a86;
}
/* Lane kernels of two_arm_bar_control_batch.c (linked into the same library). */
void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_RF, scalar and batch (template derive/templates/run_common.c).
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
#define two_arm_bar_RF_NA 2
#define two_arm_bar_RF_NQ 7
#define two_arm_bar_RF_NZ 5
#define two_arm_bar_RF_NY (2 * 5)
#define two_arm_bar_RF_NL 1
#define two_arm_bar_RF_NP 46

/* Record offsets (two_arm_bar_RF_R_<signal>) and metric indices (two_arm_bar_RF_M_<metric>), generated from the
 * one declaration in coopdyn.signals. */
#define two_arm_bar_RF_R_q 0
#define two_arm_bar_RF_R_qd 7
#define two_arm_bar_RF_R_f_grasp 14
#define two_arm_bar_RF_R_internal 18
#define two_arm_bar_RF_R_energy 19
#define two_arm_bar_RF_R_constraint_residual 20
#define two_arm_bar_RF_R_ee_pos 21
#define two_arm_bar_RF_R_f_contact 25
#define two_arm_bar_RF_R_contact_point 27
#define two_arm_bar_RF_R_penetration 29
#define two_arm_bar_RF_R_pose_des 30
#define two_arm_bar_RF_R_vel_des 33
#define two_arm_bar_RF_R_acc_des 36
#define two_arm_bar_RF_R_ee_pos_des 39
#define two_arm_bar_RF_R_internal_des 43
#define two_arm_bar_RF_R_tau_cmd 44
#define two_arm_bar_RF_R_tau 48
#define two_arm_bar_RF_R_saturated 52
#define two_arm_bar_RF_R_END 56
#define two_arm_bar_RF_M_pos_err_max 0
#define two_arm_bar_RF_M_pos_err_rms 1
#define two_arm_bar_RF_M_phi_err_max 2
#define two_arm_bar_RF_M_y_err_steady 3
#define two_arm_bar_RF_M_phi_err_steady 4
#define two_arm_bar_RF_M_ee_err_max 5
#define two_arm_bar_RF_M_ee_err_rms 6
#define two_arm_bar_RF_M_contact_force_peak 7
#define two_arm_bar_RF_M_contact_force_steady 8
#define two_arm_bar_RF_M_contact_start 9
#define two_arm_bar_RF_M_internal_err_max 10
#define two_arm_bar_RF_M_internal_err_rms 11
#define two_arm_bar_RF_M_internal_err_peak_time 12
#define two_arm_bar_RF_M_internal_err_max_post_impact 13
#define two_arm_bar_RF_M_err_max_inflection 14
#define two_arm_bar_RF_M_grasp_force_peak 15
#define two_arm_bar_RF_M_torque_peak 16
#define two_arm_bar_RF_M_saturation_time_max 17
#define two_arm_bar_RF_M_constraint_residual_max 18
#define two_arm_bar_RF_M_vel_err_steady_max 19
#define two_arm_bar_RF_M_omega_err_steady_max 20
#define two_arm_bar_RF_M_energy_max 21
#define two_arm_bar_RF_M_energy_final 22
#define two_arm_bar_RF_M_phi_err_rms 23
#define two_arm_bar_RF_M_pose_err_sq 24
#define two_arm_bar_RF_M_ee_err_sq 25
#define two_arm_bar_RF_M_internal_err_sq 26
#define two_arm_bar_RF_M_torque_sq 27
#define two_arm_bar_RF_M_contact_force_sq 28
#define two_arm_bar_RF_M_END 29

static const int two_arm_bar_RF_rigid[2] = {1, 0};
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

static const int two_arm_bar_RF_arm_of[4] = {0, 0, 1, 1};     /* arm of each joint */
static const int two_arm_bar_RF_wrench_of[2] = {0, 2};  /* offset of each arm's grasp wrench */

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

/* Summary metrics (manifest "metric_names", definitions: coopdyn.signals) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s, rho^2 of the
 * pose cost [m^2], the control period [s] (the weight of a control sample in the integral costs). */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real j_pose, j_ee, j_int, j_tau, j_fc;  /* integral costs */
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
  enum { NA = 2, NQ = 7, NL = 1, NJ = 4, NF = 4, NC = 1 };  /* NC contact pairs */
  const casadi_real *mq = row0 + two_arm_bar_RF_R_q, *mqd = row0 + two_arm_bar_RF_R_qd, *mf = row0 + two_arm_bar_RF_R_f_grasp;
  const casadi_real *mt = row0 + two_arm_bar_RF_R_internal, *mres = row0 + two_arm_bar_RF_R_constraint_residual;
  const casadi_real *mee = row0 + two_arm_bar_RF_R_ee_pos, *mfc = row0 + two_arm_bar_RF_R_f_contact, *mpen = row0 + two_arm_bar_RF_R_penetration;
  const casadi_real *pose_des = row0 + two_arm_bar_RF_R_pose_des, *vel_des = row0 + two_arm_bar_RF_R_vel_des;
  const casadi_real *ee_des = row0 + two_arm_bar_RF_R_ee_pos_des, *t_des = row0 + two_arm_bar_RF_R_internal_des;
  const casadi_real *tau = row0 + two_arm_bar_RF_R_tau, energy = row0[two_arm_bar_RF_R_energy];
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
    const casadi_real* fi = mf + two_arm_bar_RF_wrench_of[i];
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
    if (fabs(tau[i]) > a->tau_arm[two_arm_bar_RF_arm_of[i]]) a->tau_arm[two_arm_bar_RF_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_bar_RF_acc_finish(const two_arm_bar_RF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 1, NJ = 4 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
#define M_(name) metrics[two_arm_bar_RF_M_##name]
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
  for (i = 0; i < NA; ++i) metrics[two_arm_bar_RF_M_END + i] = a->tau_arm[i], metrics[two_arm_bar_RF_M_END + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[two_arm_bar_RF_M_END + NA + two_arm_bar_RF_arm_of[i]]) metrics[two_arm_bar_RF_M_END + NA + two_arm_bar_RF_arm_of[i]] = sat_time[i];
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_RF with a control law (template derive/templates/batch_loop.c):
 * law->f_v is the law's lane kernel (its own library, compiled with the same lane count).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_RF_law_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (NJ), p (NP), lp (law->nlp), sched (NSCH), task_data (ntask, all members
 * of one kind: runtime/tasks.py),
 * wp (NWP), w_ext (3), tau_max (NJ), measure (1), mpar (6); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_RF_law_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (NJ), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * sens: the sensitivities' hooks (cd_sens_v_t, run_common.c), NULL in a plain batch.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_RF_law_batch(
    const cd_law_t* law, long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* lp, const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics, const cd_sens_v_t* sens)
{
  enum { W = CD_LANES, NA = 2, NJ = 4, NF = 4, NQ = 7, NY = 2 * 5, NL = 1, NBASE = 56, NPLANT = 30,
         NP = 46, NSCH = 4, NPP = 7, NWP = 8, NMET = 33 };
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
    two_arm_bar_RF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_RF_acc_init(&acc[l]);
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
#define two_arm_bar_RF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_RF_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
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
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_RF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; two_arm_bar_path_v(a, o); }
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
          if (bad_cmd) { two_arm_bar_RF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_RF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_RF_acc_row(&acc[l], rw0, t, mpar + 6 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_RF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
      if (sens) {  /* the step and its tangents in one */
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv};
        sens->step(sens->ctx, m0, a, y_new);
      } else {
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_RF_cstep_v(a, o);
      }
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
 * NP = 46 plant parameters and NWP = 8 wall parameters.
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
  out[5] = 4; out[6] = 46; out[7] = 8; out[8] = 31; out[9] = 30;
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
  enum { W = CD_LANES, NY = 10, NR = 4, NQ = 7, NS = 2, NP = 46 };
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
  enum { W = CD_LANES, NY = 10, NR = 4, NQ = 7, NS = 2, NT = 4, NP = 46,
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
  enum { W = CD_LANES, NY = 10, NR = 4, NT = 4, NP = 46, NWP = 8, NROW = 30 };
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
 * Control sample of a control law for every running member of a two_arm_bar_RF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_RF_fmeas), the path (two_arm_bar_path) and the law's lane kernel law->f_v. lp (law->nlp),
 * sched (NSCH), task_data (ntask) and q0 (NT) are shared; xs (n, NX) holds the law's states, member-major.
 * Outputs, member-major, written for running members only (status 0): law_tau (n, NT), xs_next
 * (n, NX), t_des (n, NL), ee_des (n, NEE), task (n, 9): the law's desired pose, velocity and
 * acceleration (its published targets, else the task's), as the controlled run records them.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_RF_law_sample_v(two_arm_bar_RF_stepper_t* c, const cd_law_t* law, long long measure, const casadi_real* lp,
    const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* q0, const casadi_real* xs,
    casadi_real* law_tau, casadi_real* xs_next, casadi_real* t_des, casadi_real* ee_des, casadi_real* task_out)
{
  enum { W = CD_LANES, NY = 10, NQ = 7, NT = 4, NP = 46, NWP = 8, NL = 1,
         NF = 4, NEE = 2 * 2, NSCH = 4, NPP = 7 };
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
      two_arm_bar_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      two_arm_bar_RF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; two_arm_bar_path_v(a, o); }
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

CASADI_SYMBOL_EXPORT int two_arm_bar_RF_batch_lanes(void) { return CD_LANES; }
