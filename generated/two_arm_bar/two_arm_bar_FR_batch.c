/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps FR.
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

static void two_arm_bar_FR_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16;
  a0 = arg[0][3];
  res[0][0] = a0;
  a0 = arg[0][4];
  res[0][1] = a0;
  a1 = arg[2][23];
  a2 = arg[2][24];
  a3 = arg[0][0];
  a4 = arg[0][2];
  a5 = cd_vcos(a4);
  a6 = arg[2][33];
  a7 = a5 * a6;
  a8 = cd_vsin(a4);
  a9 = arg[2][34];
  a10 = a8 * a9;
  a7 = a7 - a10;
  a10 = a3 + a7;
  a11 = arg[2][21];
  a10 = a10 - a11;
  a11 = a10 * a10;
  a12 = arg[0][1];
  a8 = a8 * a6;
  a5 = a5 * a9;
  a8 = a8 + a5;
  a5 = a12 + a8;
  a9 = arg[2][22];
  a5 = a5 - a9;
  a9 = a5 * a5;
  a11 = a11 + a9;
  a9 = a1 * a1;
  a9 = a11 - a9;
  a6 = a2 * a2;
  a9 = a9 - a6;
  a6 = cd_splat(2.0) * a1;
  a6 = a6 * a2;
  a9 = a9 / a6;
  a6 = a2 * a9;
  a6 = a1 + a6;
  a13 = a6 * a5;
  a14 = arg[2][37];
  a15 = cd_splat(1.0);
  a16 = a9 * a9;
  a15 = a15 - a16;
  a15 = cd_vsqrt(a15);
  a14 = a14 * a15;
  a2 = a2 * a14;
  a15 = a2 * a10;
  a13 = a13 - a15;
  a13 = a13 / a11;
  a6 = a6 * a10;
  a2 = a2 * a5;
  a6 = a6 + a2;
  a6 = a6 / a11;
  a11 = cd_vatan2(a13, a6);
  a2 = cd_splat(6.283185307179586);
  a15 = arg[1][2];
  a15 = a11 - a15;
  a16 = cd_splat(3.141592653589793);
  a15 = a15 + a16;
  a15 = a15 / a2;
  a15 = cd_vfloor(a15);
  a15 = a2 * a15;
  a11 = a11 - a15;
  res[0][2] = a11;
  a9 = cd_vatan2(a14, a9);
  a11 = arg[1][3];
  a11 = a9 - a11;
  a11 = a11 + a16;
  a11 = a11 / a2;
  a11 = cd_vfloor(a11);
  a2 = a2 * a11;
  a9 = a9 - a2;
  res[0][3] = a9;
  res[0][4] = a3;
  res[0][5] = a12;
  res[0][6] = a4;
  a4 = arg[0][8];
  res[1][0] = a4;
  a4 = arg[0][9];
  res[1][1] = a4;
  a6 = a1 * a6;
  a6 = a10 - a6;
  a1 = a1 * a13;
  a1 = a5 - a1;
  a13 = a1 * a10;
  a4 = a5 * a6;
  a13 = a13 - a4;
  a6 = a6 / a13;
  a4 = arg[0][5];
  a12 = arg[0][7];
  a8 = a12 * a8;
  a8 = a4 - a8;
  a6 = a6 * a8;
  a1 = a1 / a13;
  a3 = arg[0][6];
  a7 = a12 * a7;
  a7 = a3 + a7;
  a1 = a1 * a7;
  a6 = a6 + a1;
  res[1][2] = a6;
  a10 = a10 / a13;
  a10 = a10 * a8;
  a5 = a5 / a13;
  a5 = a5 * a7;
  a10 = a10 + a5;
  a10 = -a10;
  res[1][3] = a10;
  res[1][4] = a4;
  res[1][5] = a3;
  res[1][6] = a12;
  a0 = cd_vsin(a0);
  res[2][0] = a0;
  res[2][1] = a14;
}
static void two_arm_bar_FR_cstep_v(const cdv* const* arg, cdv* const* res)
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
  a27 = arg[3][42];
  a28 = arg[3][44];
  a29 = a27 * a28;
  a26 = a26 + a29;
  a30 = arg[3][14];
  a31 = arg[3][0];
  a32 = arg[0][3];
  a33 = cd_vcos(a32);
  a34 = arg[3][2];
  a35 = a33 * a34;
  a36 = arg[0][4];
  a37 = a32 + a36;
  a38 = cd_vcos(a37);
  a39 = arg[3][3];
  a40 = a38 * a39;
  a41 = a35 + a40;
  a42 = a31 + a41;
  a43 = arg[3][12];
  a44 = a9 * a43;
  a45 = arg[3][13];
  a46 = a12 * a45;
  a44 = a44 - a46;
  a46 = a0 + a44;
  a42 = a42 - a46;
  a42 = a30 * a42;
  a46 = arg[3][15];
  a47 = cd_vsin(a32);
  a48 = a34 * a47;
  a37 = cd_vsin(a37);
  a49 = a39 * a37;
  a50 = a48 + a49;
  a51 = arg[0][8];
  a52 = a50 * a51;
  a53 = arg[0][9];
  a54 = a49 * a53;
  a52 = a52 + a54;
  a54 = a12 * a43;
  a55 = a9 * a45;
  a54 = a54 + a55;
  a55 = a23 * a54;
  a55 = a3 - a55;
  a52 = a52 + a55;
  a52 = a46 * a52;
  a42 = a42 - a52;
  a26 = a26 + a42;
  a52 = arg[3][33];
  a55 = a9 * a52;
  a56 = arg[3][34];
  a57 = a12 * a56;
  a55 = a55 - a57;
  a57 = a0 + a55;
  a58 = arg[3][21];
  a57 = a57 - a58;
  a59 = arg[3][23];
  a60 = arg[3][24];
  a61 = a57 * a57;
  a12 = a12 * a52;
  a9 = a9 * a56;
  a12 = a12 + a9;
  a9 = a17 + a12;
  a62 = arg[3][22];
  a9 = a9 - a62;
  a63 = a9 * a9;
  a61 = a61 + a63;
  a63 = a59 * a59;
  a64 = a61 - a63;
  a65 = a60 * a60;
  a64 = a64 - a65;
  a66 = cd_splat(2.0) * a59;
  a66 = a66 * a60;
  a64 = a64 / a66;
  a67 = a60 * a64;
  a67 = a59 + a67;
  a68 = a67 * a57;
  a69 = arg[3][37];
  a70 = cd_splat(1.0);
  a64 = a64 * a64;
  a64 = a70 - a64;
  a64 = cd_vsqrt(a64);
  a64 = a69 * a64;
  a64 = a60 * a64;
  a71 = a64 * a9;
  a68 = a68 + a71;
  a68 = a68 / a61;
  a71 = a59 * a68;
  a71 = a57 - a71;
  a67 = a67 * a9;
  a64 = a64 * a57;
  a67 = a67 - a64;
  a67 = a67 / a61;
  a61 = a59 * a67;
  a64 = a9 - a61;
  a72 = a64 * a57;
  a73 = a9 * a71;
  a72 = a72 - a73;
  a73 = a71 / a72;
  a74 = arg[1][2];
  a75 = arg[3][30];
  a76 = a68 * a75;
  a76 = a76 * a28;
  a77 = arg[3][25];
  a76 = a76 * a77;
  a78 = arg[3][29];
  a79 = arg[3][45];
  a80 = a79 * a77;
  a80 = a78 * a80;
  a81 = a68 * a80;
  a76 = a76 - a81;
  a81 = a71 / a60;
  a82 = cd_splat(2.0) * a81;
  a83 = arg[3][31];
  a82 = a82 * a83;
  a82 = a82 * a59;
  a84 = arg[3][26];
  a82 = a82 * a84;
  a82 = a82 * a67;
  a85 = a23 * a12;
  a85 = a3 - a85;
  a86 = a73 * a85;
  a87 = a64 / a72;
  a88 = a23 * a55;
  a88 = a25 + a88;
  a89 = a87 * a88;
  a86 = a86 + a89;
  a82 = a82 * a86;
  a57 = a57 / a72;
  a85 = a57 * a85;
  a9 = a9 / a72;
  a88 = a9 * a88;
  a85 = a85 + a88;
  a82 = a82 * a85;
  a76 = a76 - a82;
  a82 = a81 * a83;
  a82 = a82 * a59;
  a82 = a82 * a84;
  a82 = a82 * a67;
  a88 = a85 * a85;
  a82 = a82 * a88;
  a76 = a76 + a82;
  a82 = arg[3][32];
  a72 = a81 * a82;
  a89 = a72 * a28;
  a89 = a89 * a84;
  a76 = a76 + a89;
  a89 = a78 * a28;
  a89 = a89 * a77;
  a90 = a89 * a67;
  a76 = a76 + a90;
  a90 = a75 * a79;
  a90 = a90 * a77;
  a91 = a90 * a67;
  a76 = a76 + a91;
  a91 = a83 * a28;
  a91 = a91 * a84;
  a92 = a64 / a60;
  a93 = a91 * a92;
  a76 = a76 + a93;
  a93 = a82 * a79;
  a93 = a93 * a84;
  a94 = a93 * a92;
  a76 = a76 + a94;
  a94 = a28 * a59;
  a94 = a94 * a84;
  a95 = a94 * a67;
  a76 = a76 + a95;
  a95 = a68 * a59;
  a96 = a79 * a84;
  a97 = a95 * a96;
  a76 = a76 - a97;
  a97 = a86 * a85;
  a97 = -a97;
  a97 = cd_splat(2.0) * a97;
  a98 = a84 * a92;
  a99 = a82 * a98;
  a100 = a97 * a99;
  a100 = a100 * a61;
  a76 = a76 - a100;
  a100 = a99 * a61;
  a100 = a100 * a88;
  a76 = a76 - a100;
  a100 = a81 * a84;
  a101 = a82 * a100;
  a102 = a95 * a88;
  a103 = a101 * a102;
  a76 = a76 - a103;
  a103 = a95 * a97;
  a104 = a101 * a103;
  a76 = a76 - a104;
  a98 = a83 * a98;
  a102 = a98 * a102;
  a76 = a76 - a102;
  a103 = a98 * a103;
  a76 = a76 - a103;
  a103 = a83 * a96;
  a102 = a81 * a103;
  a76 = a76 - a102;
  a104 = arg[3][38];
  a105 = a104 * a86;
  a76 = a76 + a105;
  a76 = a74 - a76;
  a105 = a73 * a76;
  a106 = arg[1][3];
  a107 = a28 * a84;
  a72 = a72 * a107;
  a108 = a83 * a107;
  a109 = a92 * a108;
  a72 = a72 + a109;
  a109 = a82 * a96;
  a110 = a92 * a109;
  a72 = a72 + a110;
  a86 = a86 * a86;
  a110 = a61 * a86;
  a111 = a110 * a99;
  a72 = a72 + a111;
  a100 = a83 * a100;
  a111 = a110 * a100;
  a72 = a72 - a111;
  a111 = a95 * a86;
  a112 = a101 * a111;
  a72 = a72 + a112;
  a112 = a98 * a111;
  a72 = a72 + a112;
  a72 = a72 - a102;
  a102 = arg[3][39];
  a85 = a102 * a85;
  a72 = a72 - a85;
  a72 = a106 - a72;
  a85 = a57 * a72;
  a105 = a105 - a85;
  a85 = arg[3][27];
  a78 = a78 * a78;
  a68 = a68 * a68;
  a112 = a77 * a68;
  a113 = a78 * a112;
  a113 = a85 + a113;
  a114 = a75 * a75;
  a112 = a112 * a114;
  a113 = a113 + a112;
  a67 = a67 * a67;
  a112 = a77 * a67;
  a115 = a78 * a112;
  a113 = a113 + a115;
  a112 = a114 * a112;
  a113 = a113 + a112;
  a112 = a63 * a84;
  a68 = a68 * a112;
  a113 = a113 + a68;
  a67 = a67 * a112;
  a113 = a113 + a67;
  a99 = a95 * a99;
  a67 = cd_splat(2.0) * a99;
  a113 = a113 - a67;
  a95 = a95 * a100;
  a100 = cd_splat(2.0) * a95;
  a113 = a113 + a100;
  a101 = a61 * a101;
  a100 = cd_splat(2.0) * a101;
  a113 = a113 + a100;
  a61 = a61 * a98;
  a98 = cd_splat(2.0) * a61;
  a113 = a113 + a98;
  a98 = arg[3][28];
  a100 = a83 * a83;
  a81 = a81 * a81;
  a81 = a81 * a84;
  a67 = a100 * a81;
  a67 = a98 + a67;
  a68 = a82 * a82;
  a81 = a81 * a68;
  a67 = a67 + a81;
  a92 = a92 * a92;
  a92 = a84 * a92;
  a81 = a100 * a92;
  a67 = a67 + a81;
  a92 = a68 * a92;
  a67 = a67 + a92;
  a113 = a113 + a67;
  a92 = arg[3][40];
  a113 = a113 + a92;
  a81 = a73 * a113;
  a95 = a95 - a99;
  a95 = a95 + a101;
  a95 = a95 + a61;
  a95 = a95 + a67;
  a61 = a57 * a95;
  a81 = a81 - a61;
  a61 = a81 * a73;
  a101 = a73 * a95;
  a99 = arg[3][41];
  a67 = a67 + a99;
  a115 = a57 * a67;
  a101 = a101 - a115;
  a115 = a101 * a57;
  a61 = a61 - a115;
  a115 = a71 * a97;
  a116 = a71 * a86;
  a115 = a115 + a116;
  a71 = a71 * a88;
  a115 = a115 + a71;
  a115 = a115 + a111;
  a111 = a23 * a23;
  a71 = a111 * a55;
  a115 = a115 - a71;
  a71 = a61 * a115;
  a81 = a81 * a87;
  a101 = a101 * a9;
  a81 = a81 - a101;
  a97 = a97 * a64;
  a97 = a97 + a110;
  a86 = a64 * a86;
  a97 = a97 + a86;
  a64 = a64 * a88;
  a97 = a97 + a64;
  a111 = a111 * a12;
  a97 = a97 - a111;
  a111 = a81 * a97;
  a71 = a71 + a111;
  a105 = a105 - a71;
  a26 = a26 + a105;
  a71 = a27 + a61;
  a111 = a26 / a71;
  a113 = a87 * a113;
  a64 = a9 * a95;
  a113 = a113 - a64;
  a73 = a113 * a73;
  a95 = a87 * a95;
  a67 = a9 * a67;
  a95 = a95 - a67;
  a57 = a95 * a57;
  a73 = a73 - a57;
  a57 = a73 / a71;
  a67 = arg[2][1];
  a14 = a14 * a16;
  a64 = cd_vif0(a19, a14);
  a64 = a67 + a64;
  a88 = a27 * a79;
  a64 = a64 + a88;
  a86 = arg[3][1];
  a110 = a86 + a50;
  a101 = a17 + a54;
  a110 = a110 - a101;
  a110 = a30 * a110;
  a101 = a41 * a51;
  a116 = a40 * a53;
  a101 = a101 + a116;
  a116 = a23 * a44;
  a116 = a25 + a116;
  a101 = a101 - a116;
  a101 = a46 * a101;
  a110 = a110 + a101;
  a64 = a64 + a110;
  a76 = a87 * a76;
  a72 = a9 * a72;
  a76 = a76 - a72;
  a115 = a73 * a115;
  a113 = a113 * a87;
  a95 = a95 * a9;
  a113 = a113 - a95;
  a97 = a113 * a97;
  a115 = a115 + a97;
  a76 = a76 - a115;
  a64 = a64 + a76;
  a115 = a57 * a26;
  a64 = a64 - a115;
  a115 = a27 + a113;
  a97 = a57 * a57;
  a97 = a97 * a71;
  a115 = a115 - a97;
  a97 = a64 / a115;
  a113 = a55 * a113;
  a81 = a12 * a81;
  a113 = a113 - a81;
  a73 = a55 * a73;
  a61 = a12 * a61;
  a73 = a73 - a61;
  a61 = a73 / a71;
  a81 = a61 * a57;
  a81 = a81 * a71;
  a81 = a113 - a81;
  a81 = a81 / a115;
  a95 = arg[2][2];
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a19 = cd_vif0(a19, a18);
  a11 = a11 - a19;
  a11 = a95 + a11;
  a44 = a44 * a110;
  a54 = a54 * a42;
  a44 = a44 - a54;
  a11 = a11 + a44;
  a76 = a55 * a76;
  a105 = a12 * a105;
  a76 = a76 - a105;
  a11 = a11 + a76;
  a26 = a61 * a26;
  a64 = a81 * a64;
  a26 = a26 + a64;
  a11 = a11 - a26;
  a26 = arg[3][43];
  a113 = a113 * a55;
  a73 = a73 * a12;
  a113 = a113 - a73;
  a113 = a26 + a113;
  a73 = a61 * a61;
  a73 = a73 * a71;
  a71 = a81 * a81;
  a71 = a71 * a115;
  a73 = a73 + a71;
  a113 = a113 - a73;
  a11 = a11 / a113;
  a81 = a81 * a11;
  a97 = a97 - a81;
  a57 = a57 * a97;
  a61 = a61 * a11;
  a57 = a57 + a61;
  a111 = a111 - a57;
  a57 = a4 * a111;
  a57 = a3 + a57;
  a61 = cd_splat(2.0) * a57;
  a61 = a3 + a61;
  a81 = a4 * a3;
  a81 = a0 + a81;
  a113 = a4 * a23;
  a113 = a8 + a113;
  a73 = cd_vcos(a113);
  a71 = a73 * a10;
  a113 = cd_vsin(a113);
  a115 = a113 * a13;
  a71 = a71 - a115;
  a115 = a81 + a71;
  a115 = a115 - a15;
  a115 = a7 * a115;
  a12 = a4 * a25;
  a12 = a17 + a12;
  a55 = a113 * a10;
  a64 = a73 * a13;
  a55 = a55 + a64;
  a64 = a12 + a55;
  a64 = a64 - a20;
  a64 = a16 * a64;
  a115 = a115 + a64;
  a64 = -a115;
  a64 = cd_b2d(a6 < a64);
  a115 = a21 * a115;
  a76 = a4 * a11;
  a76 = a23 + a76;
  a105 = a76 * a55;
  a105 = a57 - a105;
  a105 = a7 * a105;
  a44 = a4 * a97;
  a44 = a25 + a44;
  a54 = a76 * a71;
  a54 = a44 + a54;
  a54 = a16 * a54;
  a105 = a105 + a54;
  a105 = a22 * a105;
  a115 = a115 + a105;
  a115 = -a115;
  a115 = cd_vfmax(a6, a115);
  a105 = a115 * a7;
  a54 = cd_vif0(a64, a105);
  a54 = a5 + a54;
  a54 = a54 + a29;
  a19 = a4 * a51;
  a19 = a32 + a19;
  a18 = cd_vcos(a19);
  a24 = a18 * a34;
  a14 = a4 * a53;
  a14 = a36 + a14;
  a14 = a19 + a14;
  a9 = cd_vcos(a14);
  a87 = a9 * a39;
  a72 = a24 + a87;
  a101 = a31 + a72;
  a116 = a73 * a43;
  a117 = a113 * a45;
  a116 = a116 - a117;
  a117 = a81 + a116;
  a101 = a101 - a117;
  a101 = a30 * a101;
  a19 = cd_vsin(a19);
  a117 = a34 * a19;
  a14 = cd_vsin(a14);
  a118 = a39 * a14;
  a119 = a117 + a118;
  a120 = arg[3][7];
  a121 = arg[3][10];
  a122 = a121 * a121;
  a123 = a38 * a38;
  a124 = arg[3][5];
  a123 = a123 * a124;
  a125 = a122 * a123;
  a125 = a120 + a125;
  a126 = arg[3][11];
  a127 = a126 * a126;
  a123 = a123 * a127;
  a125 = a125 + a123;
  a123 = a37 * a37;
  a123 = a124 * a123;
  a128 = a122 * a123;
  a125 = a125 + a128;
  a123 = a127 * a123;
  a125 = a125 + a123;
  a123 = arg[3][20];
  a128 = a125 + a123;
  a129 = arg[3][6];
  a130 = arg[3][8];
  a131 = a130 * a130;
  a132 = arg[3][4];
  a133 = a33 * a33;
  a134 = a132 * a133;
  a135 = a131 * a134;
  a135 = a129 + a135;
  a136 = arg[3][9];
  a137 = a136 * a136;
  a134 = a134 * a137;
  a135 = a135 + a134;
  a134 = a47 * a47;
  a138 = a132 * a134;
  a139 = a131 * a138;
  a135 = a135 + a139;
  a138 = a137 * a138;
  a135 = a135 + a138;
  a138 = a34 * a34;
  a138 = a138 * a124;
  a133 = a133 * a138;
  a135 = a135 + a133;
  a134 = a134 * a138;
  a135 = a135 + a134;
  a134 = a124 * a37;
  a133 = a126 * a134;
  a139 = a35 * a133;
  a140 = cd_splat(2.0) * a139;
  a135 = a135 - a140;
  a140 = a38 * a124;
  a141 = a121 * a140;
  a142 = a35 * a141;
  a143 = cd_splat(2.0) * a142;
  a135 = a135 + a143;
  a140 = a126 * a140;
  a143 = a48 * a140;
  a144 = cd_splat(2.0) * a143;
  a135 = a135 + a144;
  a134 = a121 * a134;
  a144 = a48 * a134;
  a145 = cd_splat(2.0) * a144;
  a135 = a135 + a145;
  a135 = a135 + a125;
  a145 = arg[3][19];
  a135 = a135 + a145;
  a146 = a135 * a128;
  a142 = a142 - a139;
  a142 = a142 + a143;
  a142 = a142 + a144;
  a142 = a142 + a125;
  a125 = a142 * a142;
  a146 = a146 - a125;
  a128 = a128 / a146;
  a125 = arg[1][0];
  a144 = a33 * a136;
  a144 = a144 * a28;
  a144 = a144 * a132;
  a143 = a79 * a132;
  a143 = a130 * a143;
  a33 = a33 * a143;
  a144 = a144 - a33;
  a33 = cd_splat(2.0) * a38;
  a33 = a33 * a121;
  a33 = a33 * a34;
  a33 = a33 * a124;
  a33 = a33 * a47;
  a33 = a33 * a51;
  a33 = a33 * a53;
  a144 = a144 + a33;
  a33 = a38 * a121;
  a33 = a33 * a34;
  a33 = a33 * a124;
  a33 = a33 * a47;
  a139 = a53 * a53;
  a33 = a33 * a139;
  a144 = a144 + a33;
  a33 = a38 * a126;
  a147 = a33 * a28;
  a147 = a147 * a124;
  a144 = a144 + a147;
  a130 = a130 * a28;
  a130 = a130 * a132;
  a147 = a130 * a47;
  a144 = a144 + a147;
  a147 = a136 * a79;
  a147 = a147 * a132;
  a148 = a147 * a47;
  a144 = a144 + a148;
  a148 = a121 * a28;
  a148 = a148 * a124;
  a149 = a148 * a37;
  a144 = a144 + a149;
  a149 = a126 * a79;
  a149 = a149 * a124;
  a150 = a149 * a37;
  a144 = a144 + a150;
  a150 = a28 * a34;
  a150 = a150 * a124;
  a47 = a150 * a47;
  a144 = a144 + a47;
  a79 = a79 * a124;
  a47 = a35 * a79;
  a144 = a144 - a47;
  a47 = a51 * a53;
  a47 = cd_splat(2.0) * a47;
  a151 = a47 * a133;
  a151 = a151 * a48;
  a144 = a144 - a151;
  a151 = a133 * a48;
  a151 = a151 * a139;
  a144 = a144 - a151;
  a139 = a35 * a139;
  a151 = a140 * a139;
  a144 = a144 - a151;
  a47 = a35 * a47;
  a151 = a140 * a47;
  a144 = a144 - a151;
  a139 = a134 * a139;
  a144 = a144 - a139;
  a47 = a134 * a47;
  a144 = a144 - a47;
  a47 = a121 * a79;
  a38 = a38 * a47;
  a144 = a144 - a38;
  a139 = arg[3][17];
  a151 = a139 * a51;
  a144 = a144 + a151;
  a144 = a125 - a144;
  a41 = a41 * a110;
  a50 = a50 * a42;
  a41 = a41 - a50;
  a144 = a144 - a41;
  a128 = a128 * a144;
  a142 = a142 / a146;
  a41 = arg[1][1];
  a50 = a28 * a124;
  a33 = a33 * a50;
  a151 = a121 * a50;
  a152 = a37 * a151;
  a33 = a33 + a152;
  a152 = a126 * a79;
  a37 = a37 * a152;
  a33 = a33 + a37;
  a37 = a51 * a51;
  a48 = a48 * a37;
  a133 = a48 * a133;
  a33 = a33 + a133;
  a48 = a48 * a141;
  a33 = a33 - a48;
  a35 = a35 * a37;
  a140 = a140 * a35;
  a33 = a33 + a140;
  a134 = a134 * a35;
  a33 = a33 + a134;
  a33 = a33 - a38;
  a38 = arg[3][18];
  a134 = a38 * a53;
  a33 = a33 + a134;
  a33 = a41 - a33;
  a40 = a40 * a110;
  a49 = a49 * a42;
  a40 = a40 - a49;
  a33 = a33 - a40;
  a40 = a142 * a33;
  a128 = a128 - a40;
  a40 = a4 * a128;
  a40 = a51 + a40;
  a49 = a119 * a40;
  a135 = a135 / a146;
  a135 = a135 * a33;
  a142 = a142 * a144;
  a135 = a135 - a142;
  a142 = a4 * a135;
  a142 = a53 + a142;
  a144 = a118 * a142;
  a49 = a49 + a144;
  a144 = a113 * a43;
  a33 = a73 * a45;
  a144 = a144 + a33;
  a33 = a76 * a144;
  a33 = a57 - a33;
  a49 = a49 + a33;
  a49 = a46 * a49;
  a101 = a101 - a49;
  a54 = a54 + a101;
  a49 = a73 * a52;
  a33 = a113 * a56;
  a49 = a49 - a33;
  a81 = a81 + a49;
  a81 = a81 - a58;
  a33 = a81 * a81;
  a113 = a113 * a52;
  a73 = a73 * a56;
  a113 = a113 + a73;
  a73 = a12 + a113;
  a73 = a73 - a62;
  a146 = a73 * a73;
  a33 = a33 + a146;
  a146 = a33 - a63;
  a146 = a146 - a65;
  a146 = a146 / a66;
  a42 = a60 * a146;
  a42 = a59 + a42;
  a110 = a42 * a81;
  a146 = a146 * a146;
  a146 = a70 - a146;
  a146 = cd_vsqrt(a146);
  a146 = a69 * a146;
  a146 = a60 * a146;
  a134 = a146 * a73;
  a110 = a110 + a134;
  a110 = a110 / a33;
  a134 = a59 * a110;
  a134 = a81 - a134;
  a42 = a42 * a73;
  a146 = a146 * a81;
  a42 = a42 - a146;
  a42 = a42 / a33;
  a33 = a59 * a42;
  a146 = a73 - a33;
  a35 = a146 * a81;
  a140 = a73 * a134;
  a35 = a35 - a140;
  a140 = a134 / a35;
  a37 = a110 * a75;
  a37 = a37 * a28;
  a37 = a37 * a77;
  a48 = a110 * a80;
  a37 = a37 - a48;
  a48 = a134 / a60;
  a141 = cd_splat(2.0) * a48;
  a141 = a141 * a83;
  a141 = a141 * a59;
  a141 = a141 * a84;
  a141 = a141 * a42;
  a133 = a76 * a113;
  a133 = a57 - a133;
  a153 = a140 * a133;
  a154 = a146 / a35;
  a155 = a76 * a49;
  a155 = a44 + a155;
  a156 = a154 * a155;
  a153 = a153 + a156;
  a141 = a141 * a153;
  a81 = a81 / a35;
  a133 = a81 * a133;
  a73 = a73 / a35;
  a155 = a73 * a155;
  a133 = a133 + a155;
  a141 = a141 * a133;
  a37 = a37 - a141;
  a141 = a48 * a83;
  a141 = a141 * a59;
  a141 = a141 * a84;
  a141 = a141 * a42;
  a155 = a133 * a133;
  a141 = a141 * a155;
  a37 = a37 + a141;
  a141 = a48 * a82;
  a35 = a141 * a28;
  a35 = a35 * a84;
  a37 = a37 + a35;
  a35 = a89 * a42;
  a37 = a37 + a35;
  a35 = a90 * a42;
  a37 = a37 + a35;
  a35 = a146 / a60;
  a156 = a91 * a35;
  a37 = a37 + a156;
  a156 = a93 * a35;
  a37 = a37 + a156;
  a156 = a94 * a42;
  a37 = a37 + a156;
  a156 = a110 * a59;
  a157 = a156 * a96;
  a37 = a37 - a157;
  a157 = a153 * a133;
  a157 = -a157;
  a157 = cd_splat(2.0) * a157;
  a158 = a84 * a35;
  a159 = a82 * a158;
  a160 = a157 * a159;
  a160 = a160 * a33;
  a37 = a37 - a160;
  a160 = a159 * a33;
  a160 = a160 * a155;
  a37 = a37 - a160;
  a160 = a48 * a84;
  a161 = a82 * a160;
  a162 = a156 * a155;
  a163 = a161 * a162;
  a37 = a37 - a163;
  a163 = a156 * a157;
  a164 = a161 * a163;
  a37 = a37 - a164;
  a158 = a83 * a158;
  a162 = a158 * a162;
  a37 = a37 - a162;
  a163 = a158 * a163;
  a37 = a37 - a163;
  a163 = a48 * a103;
  a37 = a37 - a163;
  a162 = a104 * a153;
  a37 = a37 + a162;
  a37 = a74 - a37;
  a162 = a140 * a37;
  a141 = a141 * a107;
  a164 = a35 * a108;
  a141 = a141 + a164;
  a164 = a35 * a109;
  a141 = a141 + a164;
  a153 = a153 * a153;
  a164 = a33 * a153;
  a165 = a164 * a159;
  a141 = a141 + a165;
  a160 = a83 * a160;
  a165 = a164 * a160;
  a141 = a141 - a165;
  a165 = a156 * a153;
  a166 = a161 * a165;
  a141 = a141 + a166;
  a166 = a158 * a165;
  a141 = a141 + a166;
  a141 = a141 - a163;
  a133 = a102 * a133;
  a141 = a141 - a133;
  a141 = a106 - a141;
  a133 = a81 * a141;
  a162 = a162 - a133;
  a110 = a110 * a110;
  a133 = a77 * a110;
  a163 = a78 * a133;
  a163 = a85 + a163;
  a133 = a133 * a114;
  a163 = a163 + a133;
  a42 = a42 * a42;
  a133 = a77 * a42;
  a166 = a78 * a133;
  a163 = a163 + a166;
  a133 = a114 * a133;
  a163 = a163 + a133;
  a110 = a110 * a112;
  a163 = a163 + a110;
  a42 = a42 * a112;
  a163 = a163 + a42;
  a159 = a156 * a159;
  a42 = cd_splat(2.0) * a159;
  a163 = a163 - a42;
  a156 = a156 * a160;
  a160 = cd_splat(2.0) * a156;
  a163 = a163 + a160;
  a161 = a33 * a161;
  a160 = cd_splat(2.0) * a161;
  a163 = a163 + a160;
  a33 = a33 * a158;
  a158 = cd_splat(2.0) * a33;
  a163 = a163 + a158;
  a48 = a48 * a48;
  a48 = a48 * a84;
  a158 = a100 * a48;
  a158 = a98 + a158;
  a48 = a48 * a68;
  a158 = a158 + a48;
  a35 = a35 * a35;
  a35 = a84 * a35;
  a48 = a100 * a35;
  a158 = a158 + a48;
  a35 = a68 * a35;
  a158 = a158 + a35;
  a163 = a163 + a158;
  a163 = a163 + a92;
  a35 = a140 * a163;
  a156 = a156 - a159;
  a156 = a156 + a161;
  a156 = a156 + a33;
  a156 = a156 + a158;
  a33 = a81 * a156;
  a35 = a35 - a33;
  a33 = a35 * a140;
  a161 = a140 * a156;
  a158 = a158 + a99;
  a159 = a81 * a158;
  a161 = a161 - a159;
  a159 = a161 * a81;
  a33 = a33 - a159;
  a159 = a134 * a157;
  a48 = a134 * a153;
  a159 = a159 + a48;
  a134 = a134 * a155;
  a159 = a159 + a134;
  a159 = a159 + a165;
  a165 = a76 * a76;
  a134 = a165 * a49;
  a159 = a159 - a134;
  a134 = a33 * a159;
  a35 = a35 * a154;
  a161 = a161 * a73;
  a35 = a35 - a161;
  a157 = a157 * a146;
  a157 = a157 + a164;
  a153 = a146 * a153;
  a157 = a157 + a153;
  a146 = a146 * a155;
  a157 = a157 + a146;
  a165 = a165 * a113;
  a157 = a157 - a165;
  a165 = a35 * a157;
  a134 = a134 + a165;
  a162 = a162 - a134;
  a54 = a54 + a162;
  a134 = a27 + a33;
  a165 = a54 / a134;
  a163 = a154 * a163;
  a146 = a73 * a156;
  a163 = a163 - a146;
  a140 = a163 * a140;
  a156 = a154 * a156;
  a158 = a73 * a158;
  a156 = a156 - a158;
  a81 = a156 * a81;
  a140 = a140 - a81;
  a81 = a140 / a134;
  a115 = a115 * a16;
  a158 = cd_vif0(a64, a115);
  a158 = a67 + a158;
  a158 = a158 + a88;
  a146 = a86 + a119;
  a12 = a12 + a144;
  a146 = a146 - a12;
  a146 = a30 * a146;
  a12 = a72 * a40;
  a155 = a87 * a142;
  a12 = a12 + a155;
  a155 = a76 * a116;
  a155 = a44 + a155;
  a12 = a12 - a155;
  a12 = a46 * a12;
  a146 = a146 + a12;
  a158 = a158 + a146;
  a37 = a154 * a37;
  a141 = a73 * a141;
  a37 = a37 - a141;
  a159 = a140 * a159;
  a163 = a163 * a154;
  a156 = a156 * a73;
  a163 = a163 - a156;
  a157 = a163 * a157;
  a159 = a159 + a157;
  a37 = a37 - a159;
  a158 = a158 + a37;
  a159 = a81 * a54;
  a158 = a158 - a159;
  a159 = a27 + a163;
  a157 = a81 * a81;
  a157 = a157 * a134;
  a159 = a159 - a157;
  a157 = a158 / a159;
  a163 = a49 * a163;
  a35 = a113 * a35;
  a163 = a163 - a35;
  a140 = a49 * a140;
  a33 = a113 * a33;
  a140 = a140 - a33;
  a33 = a140 / a134;
  a35 = a33 * a81;
  a35 = a35 * a134;
  a35 = a163 - a35;
  a35 = a35 / a159;
  a71 = a71 * a115;
  a71 = cd_vif0(a64, a71);
  a55 = a55 * a105;
  a64 = cd_vif0(a64, a55);
  a71 = a71 - a64;
  a71 = a95 + a71;
  a116 = a116 * a146;
  a144 = a144 * a101;
  a116 = a116 - a144;
  a71 = a71 + a116;
  a37 = a49 * a37;
  a162 = a113 * a162;
  a37 = a37 - a162;
  a71 = a71 + a37;
  a54 = a33 * a54;
  a158 = a35 * a158;
  a54 = a54 + a158;
  a71 = a71 - a54;
  a163 = a163 * a49;
  a140 = a140 * a113;
  a163 = a163 - a140;
  a163 = a26 + a163;
  a140 = a33 * a33;
  a140 = a140 * a134;
  a134 = a35 * a35;
  a134 = a134 * a159;
  a140 = a140 + a134;
  a163 = a163 - a140;
  a71 = a71 / a163;
  a35 = a35 * a71;
  a157 = a157 - a35;
  a81 = a81 * a157;
  a33 = a33 * a71;
  a81 = a81 + a33;
  a165 = a165 - a81;
  a81 = a4 * a165;
  a81 = a3 + a81;
  a33 = cd_splat(2.0) * a81;
  a61 = a61 + a33;
  a57 = a4 * a57;
  a57 = a0 + a57;
  a33 = a4 * a76;
  a33 = a8 + a33;
  a35 = cd_vcos(a33);
  a163 = a35 * a10;
  a33 = cd_vsin(a33);
  a140 = a33 * a13;
  a163 = a163 - a140;
  a140 = a57 + a163;
  a140 = a140 - a15;
  a140 = a7 * a140;
  a134 = a4 * a44;
  a134 = a17 + a134;
  a159 = a33 * a10;
  a113 = a35 * a13;
  a159 = a159 + a113;
  a113 = a134 + a159;
  a113 = a113 - a20;
  a113 = a16 * a113;
  a140 = a140 + a113;
  a113 = -a140;
  a113 = cd_b2d(a6 < a113);
  a140 = a21 * a140;
  a49 = a4 * a71;
  a49 = a23 + a49;
  a54 = a49 * a159;
  a54 = a81 - a54;
  a54 = a7 * a54;
  a158 = a4 * a157;
  a158 = a25 + a158;
  a37 = a49 * a163;
  a37 = a158 + a37;
  a37 = a16 * a37;
  a54 = a54 + a37;
  a54 = a22 * a54;
  a140 = a140 + a54;
  a140 = -a140;
  a140 = cd_vfmax(a6, a140);
  a54 = a140 * a7;
  a37 = cd_vif0(a113, a54);
  a37 = a5 + a37;
  a37 = a37 + a29;
  a162 = a4 * a40;
  a162 = a32 + a162;
  a116 = cd_vcos(a162);
  a144 = a116 * a34;
  a64 = a4 * a142;
  a64 = a36 + a64;
  a64 = a162 + a64;
  a55 = cd_vcos(a64);
  a105 = a55 * a39;
  a115 = a144 + a105;
  a156 = a31 + a115;
  a73 = a35 * a43;
  a154 = a33 * a45;
  a73 = a73 - a154;
  a154 = a57 + a73;
  a156 = a156 - a154;
  a156 = a30 * a156;
  a162 = cd_vsin(a162);
  a154 = a34 * a162;
  a64 = cd_vsin(a64);
  a141 = a39 * a64;
  a12 = a154 + a141;
  a155 = a9 * a9;
  a155 = a155 * a124;
  a153 = a122 * a155;
  a153 = a120 + a153;
  a155 = a155 * a127;
  a153 = a153 + a155;
  a155 = a14 * a14;
  a155 = a124 * a155;
  a164 = a122 * a155;
  a153 = a153 + a164;
  a155 = a127 * a155;
  a153 = a153 + a155;
  a155 = a153 + a123;
  a164 = a18 * a18;
  a161 = a132 * a164;
  a48 = a131 * a161;
  a48 = a129 + a48;
  a161 = a161 * a137;
  a48 = a48 + a161;
  a161 = a19 * a19;
  a160 = a132 * a161;
  a42 = a131 * a160;
  a48 = a48 + a42;
  a160 = a137 * a160;
  a48 = a48 + a160;
  a164 = a164 * a138;
  a48 = a48 + a164;
  a161 = a161 * a138;
  a48 = a48 + a161;
  a161 = a124 * a14;
  a164 = a126 * a161;
  a160 = a24 * a164;
  a42 = cd_splat(2.0) * a160;
  a48 = a48 - a42;
  a42 = a9 * a124;
  a110 = a121 * a42;
  a133 = a24 * a110;
  a166 = cd_splat(2.0) * a133;
  a48 = a48 + a166;
  a42 = a126 * a42;
  a166 = a117 * a42;
  a167 = cd_splat(2.0) * a166;
  a48 = a48 + a167;
  a161 = a121 * a161;
  a167 = a117 * a161;
  a168 = cd_splat(2.0) * a167;
  a48 = a48 + a168;
  a48 = a48 + a153;
  a48 = a48 + a145;
  a168 = a48 * a155;
  a133 = a133 - a160;
  a133 = a133 + a166;
  a133 = a133 + a167;
  a133 = a133 + a153;
  a153 = a133 * a133;
  a168 = a168 - a153;
  a155 = a155 / a168;
  a153 = a18 * a136;
  a153 = a153 * a28;
  a153 = a153 * a132;
  a18 = a18 * a143;
  a153 = a153 - a18;
  a18 = cd_splat(2.0) * a9;
  a18 = a18 * a121;
  a18 = a18 * a34;
  a18 = a18 * a124;
  a18 = a18 * a19;
  a18 = a18 * a40;
  a18 = a18 * a142;
  a153 = a153 + a18;
  a18 = a9 * a121;
  a18 = a18 * a34;
  a18 = a18 * a124;
  a18 = a18 * a19;
  a167 = a142 * a142;
  a18 = a18 * a167;
  a153 = a153 + a18;
  a18 = a9 * a126;
  a166 = a18 * a28;
  a166 = a166 * a124;
  a153 = a153 + a166;
  a166 = a130 * a19;
  a153 = a153 + a166;
  a166 = a147 * a19;
  a153 = a153 + a166;
  a166 = a148 * a14;
  a153 = a153 + a166;
  a166 = a149 * a14;
  a153 = a153 + a166;
  a19 = a150 * a19;
  a153 = a153 + a19;
  a19 = a24 * a79;
  a153 = a153 - a19;
  a19 = a40 * a142;
  a19 = cd_splat(2.0) * a19;
  a166 = a19 * a164;
  a166 = a166 * a117;
  a153 = a153 - a166;
  a166 = a164 * a117;
  a166 = a166 * a167;
  a153 = a153 - a166;
  a167 = a24 * a167;
  a166 = a42 * a167;
  a153 = a153 - a166;
  a19 = a24 * a19;
  a166 = a42 * a19;
  a153 = a153 - a166;
  a167 = a161 * a167;
  a153 = a153 - a167;
  a19 = a161 * a19;
  a153 = a153 - a19;
  a9 = a9 * a47;
  a153 = a153 - a9;
  a19 = a139 * a40;
  a153 = a153 + a19;
  a153 = a125 - a153;
  a72 = a72 * a146;
  a119 = a119 * a101;
  a72 = a72 - a119;
  a153 = a153 - a72;
  a155 = a155 * a153;
  a133 = a133 / a168;
  a18 = a18 * a50;
  a72 = a14 * a151;
  a18 = a18 + a72;
  a14 = a14 * a152;
  a18 = a18 + a14;
  a14 = a40 * a40;
  a117 = a117 * a14;
  a164 = a117 * a164;
  a18 = a18 + a164;
  a117 = a117 * a110;
  a18 = a18 - a117;
  a24 = a24 * a14;
  a42 = a42 * a24;
  a18 = a18 + a42;
  a161 = a161 * a24;
  a18 = a18 + a161;
  a18 = a18 - a9;
  a9 = a38 * a142;
  a18 = a18 + a9;
  a18 = a41 - a18;
  a87 = a87 * a146;
  a118 = a118 * a101;
  a87 = a87 - a118;
  a18 = a18 - a87;
  a87 = a133 * a18;
  a155 = a155 - a87;
  a87 = a4 * a155;
  a87 = a51 + a87;
  a118 = a12 * a87;
  a48 = a48 / a168;
  a48 = a48 * a18;
  a133 = a133 * a153;
  a48 = a48 - a133;
  a4 = a4 * a48;
  a4 = a53 + a4;
  a133 = a141 * a4;
  a118 = a118 + a133;
  a133 = a33 * a43;
  a153 = a35 * a45;
  a133 = a133 + a153;
  a153 = a49 * a133;
  a153 = a81 - a153;
  a118 = a118 + a153;
  a118 = a46 * a118;
  a156 = a156 - a118;
  a37 = a37 + a156;
  a118 = a35 * a52;
  a153 = a33 * a56;
  a118 = a118 - a153;
  a57 = a57 + a118;
  a57 = a57 - a58;
  a153 = a57 * a57;
  a33 = a33 * a52;
  a35 = a35 * a56;
  a33 = a33 + a35;
  a35 = a134 + a33;
  a35 = a35 - a62;
  a18 = a35 * a35;
  a153 = a153 + a18;
  a18 = a153 - a63;
  a18 = a18 - a65;
  a18 = a18 / a66;
  a168 = a60 * a18;
  a168 = a59 + a168;
  a101 = a168 * a57;
  a18 = a18 * a18;
  a18 = a70 - a18;
  a18 = cd_vsqrt(a18);
  a18 = a69 * a18;
  a18 = a60 * a18;
  a146 = a18 * a35;
  a101 = a101 + a146;
  a101 = a101 / a153;
  a146 = a59 * a101;
  a146 = a57 - a146;
  a168 = a168 * a35;
  a18 = a18 * a57;
  a168 = a168 - a18;
  a168 = a168 / a153;
  a153 = a59 * a168;
  a18 = a35 - a153;
  a9 = a18 * a57;
  a161 = a35 * a146;
  a9 = a9 - a161;
  a161 = a146 / a9;
  a24 = a101 * a75;
  a24 = a24 * a28;
  a24 = a24 * a77;
  a42 = a101 * a80;
  a24 = a24 - a42;
  a42 = a146 / a60;
  a14 = cd_splat(2.0) * a42;
  a14 = a14 * a83;
  a14 = a14 * a59;
  a14 = a14 * a84;
  a14 = a14 * a168;
  a117 = a49 * a33;
  a117 = a81 - a117;
  a110 = a161 * a117;
  a164 = a18 / a9;
  a72 = a49 * a118;
  a72 = a158 + a72;
  a119 = a164 * a72;
  a110 = a110 + a119;
  a14 = a14 * a110;
  a57 = a57 / a9;
  a117 = a57 * a117;
  a35 = a35 / a9;
  a72 = a35 * a72;
  a117 = a117 + a72;
  a14 = a14 * a117;
  a24 = a24 - a14;
  a14 = a42 * a83;
  a14 = a14 * a59;
  a14 = a14 * a84;
  a14 = a14 * a168;
  a72 = a117 * a117;
  a14 = a14 * a72;
  a24 = a24 + a14;
  a14 = a42 * a82;
  a9 = a14 * a28;
  a9 = a9 * a84;
  a24 = a24 + a9;
  a9 = a89 * a168;
  a24 = a24 + a9;
  a9 = a90 * a168;
  a24 = a24 + a9;
  a9 = a18 / a60;
  a119 = a91 * a9;
  a24 = a24 + a119;
  a119 = a93 * a9;
  a24 = a24 + a119;
  a119 = a94 * a168;
  a24 = a24 + a119;
  a119 = a101 * a59;
  a19 = a119 * a96;
  a24 = a24 - a19;
  a19 = a110 * a117;
  a19 = -a19;
  a19 = cd_splat(2.0) * a19;
  a167 = a84 * a9;
  a166 = a82 * a167;
  a160 = a19 * a166;
  a160 = a160 * a153;
  a24 = a24 - a160;
  a160 = a166 * a153;
  a160 = a160 * a72;
  a24 = a24 - a160;
  a160 = a42 * a84;
  a169 = a82 * a160;
  a170 = a119 * a72;
  a171 = a169 * a170;
  a24 = a24 - a171;
  a171 = a119 * a19;
  a172 = a169 * a171;
  a24 = a24 - a172;
  a167 = a83 * a167;
  a170 = a167 * a170;
  a24 = a24 - a170;
  a171 = a167 * a171;
  a24 = a24 - a171;
  a171 = a42 * a103;
  a24 = a24 - a171;
  a170 = a104 * a110;
  a24 = a24 + a170;
  a24 = a74 - a24;
  a170 = a161 * a24;
  a14 = a14 * a107;
  a172 = a9 * a108;
  a14 = a14 + a172;
  a172 = a9 * a109;
  a14 = a14 + a172;
  a110 = a110 * a110;
  a172 = a153 * a110;
  a173 = a172 * a166;
  a14 = a14 + a173;
  a160 = a83 * a160;
  a173 = a172 * a160;
  a14 = a14 - a173;
  a173 = a119 * a110;
  a174 = a169 * a173;
  a14 = a14 + a174;
  a174 = a167 * a173;
  a14 = a14 + a174;
  a14 = a14 - a171;
  a117 = a102 * a117;
  a14 = a14 - a117;
  a14 = a106 - a14;
  a117 = a57 * a14;
  a170 = a170 - a117;
  a101 = a101 * a101;
  a117 = a77 * a101;
  a171 = a78 * a117;
  a171 = a85 + a171;
  a117 = a117 * a114;
  a171 = a171 + a117;
  a168 = a168 * a168;
  a117 = a77 * a168;
  a174 = a78 * a117;
  a171 = a171 + a174;
  a117 = a114 * a117;
  a171 = a171 + a117;
  a101 = a101 * a112;
  a171 = a171 + a101;
  a168 = a168 * a112;
  a171 = a171 + a168;
  a166 = a119 * a166;
  a168 = cd_splat(2.0) * a166;
  a171 = a171 - a168;
  a119 = a119 * a160;
  a160 = cd_splat(2.0) * a119;
  a171 = a171 + a160;
  a169 = a153 * a169;
  a160 = cd_splat(2.0) * a169;
  a171 = a171 + a160;
  a153 = a153 * a167;
  a167 = cd_splat(2.0) * a153;
  a171 = a171 + a167;
  a42 = a42 * a42;
  a42 = a42 * a84;
  a167 = a100 * a42;
  a167 = a98 + a167;
  a42 = a42 * a68;
  a167 = a167 + a42;
  a9 = a9 * a9;
  a9 = a84 * a9;
  a42 = a100 * a9;
  a167 = a167 + a42;
  a9 = a68 * a9;
  a167 = a167 + a9;
  a171 = a171 + a167;
  a171 = a171 + a92;
  a9 = a161 * a171;
  a119 = a119 - a166;
  a119 = a119 + a169;
  a119 = a119 + a153;
  a119 = a119 + a167;
  a153 = a57 * a119;
  a9 = a9 - a153;
  a153 = a9 * a161;
  a169 = a161 * a119;
  a167 = a167 + a99;
  a166 = a57 * a167;
  a169 = a169 - a166;
  a166 = a169 * a57;
  a153 = a153 - a166;
  a166 = a146 * a19;
  a42 = a146 * a110;
  a166 = a166 + a42;
  a146 = a146 * a72;
  a166 = a166 + a146;
  a166 = a166 + a173;
  a173 = a49 * a49;
  a146 = a173 * a118;
  a166 = a166 - a146;
  a146 = a153 * a166;
  a9 = a9 * a164;
  a169 = a169 * a35;
  a9 = a9 - a169;
  a19 = a19 * a18;
  a19 = a19 + a172;
  a110 = a18 * a110;
  a19 = a19 + a110;
  a18 = a18 * a72;
  a19 = a19 + a18;
  a173 = a173 * a33;
  a19 = a19 - a173;
  a173 = a9 * a19;
  a146 = a146 + a173;
  a170 = a170 - a146;
  a37 = a37 + a170;
  a146 = a27 + a153;
  a173 = a37 / a146;
  a171 = a164 * a171;
  a18 = a35 * a119;
  a171 = a171 - a18;
  a161 = a171 * a161;
  a119 = a164 * a119;
  a167 = a35 * a167;
  a119 = a119 - a167;
  a57 = a119 * a57;
  a161 = a161 - a57;
  a57 = a161 / a146;
  a140 = a140 * a16;
  a167 = cd_vif0(a113, a140);
  a167 = a67 + a167;
  a167 = a167 + a88;
  a18 = a86 + a12;
  a134 = a134 + a133;
  a18 = a18 - a134;
  a18 = a30 * a18;
  a134 = a115 * a87;
  a72 = a105 * a4;
  a134 = a134 + a72;
  a72 = a49 * a73;
  a72 = a158 + a72;
  a134 = a134 - a72;
  a134 = a46 * a134;
  a18 = a18 + a134;
  a167 = a167 + a18;
  a24 = a164 * a24;
  a14 = a35 * a14;
  a24 = a24 - a14;
  a166 = a161 * a166;
  a171 = a171 * a164;
  a119 = a119 * a35;
  a171 = a171 - a119;
  a19 = a171 * a19;
  a166 = a166 + a19;
  a24 = a24 - a166;
  a167 = a167 + a24;
  a166 = a57 * a37;
  a167 = a167 - a166;
  a166 = a27 + a171;
  a19 = a57 * a57;
  a19 = a19 * a146;
  a166 = a166 - a19;
  a19 = a167 / a166;
  a171 = a118 * a171;
  a9 = a33 * a9;
  a171 = a171 - a9;
  a161 = a118 * a161;
  a153 = a33 * a153;
  a161 = a161 - a153;
  a153 = a161 / a146;
  a9 = a153 * a57;
  a9 = a9 * a146;
  a9 = a171 - a9;
  a9 = a9 / a166;
  a163 = a163 * a140;
  a163 = cd_vif0(a113, a163);
  a159 = a159 * a54;
  a113 = cd_vif0(a113, a159);
  a163 = a163 - a113;
  a163 = a95 + a163;
  a73 = a73 * a18;
  a133 = a133 * a156;
  a73 = a73 - a133;
  a163 = a163 + a73;
  a24 = a118 * a24;
  a170 = a33 * a170;
  a24 = a24 - a170;
  a163 = a163 + a24;
  a37 = a153 * a37;
  a167 = a9 * a167;
  a37 = a37 + a167;
  a163 = a163 - a37;
  a171 = a171 * a118;
  a161 = a161 * a33;
  a171 = a171 - a161;
  a171 = a26 + a171;
  a161 = a153 * a153;
  a161 = a161 * a146;
  a146 = a9 * a9;
  a146 = a146 * a166;
  a161 = a161 + a146;
  a171 = a171 - a161;
  a163 = a163 / a171;
  a9 = a9 * a163;
  a19 = a19 - a9;
  a57 = a57 * a19;
  a153 = a153 * a163;
  a57 = a57 + a153;
  a173 = a173 - a57;
  a57 = a1 * a173;
  a57 = a3 + a57;
  a61 = a61 + a57;
  a61 = a2 * a61;
  a61 = a0 + a61;
  res[0][0] = a61;
  a44 = cd_splat(2.0) * a44;
  a44 = a25 + a44;
  a61 = cd_splat(2.0) * a158;
  a44 = a44 + a61;
  a61 = a1 * a19;
  a61 = a25 + a61;
  a44 = a44 + a61;
  a44 = a2 * a44;
  a44 = a17 + a44;
  res[0][1] = a44;
  a76 = cd_splat(2.0) * a76;
  a76 = a23 + a76;
  a44 = cd_splat(2.0) * a49;
  a76 = a76 + a44;
  a44 = a1 * a163;
  a44 = a23 + a44;
  a76 = a76 + a44;
  a76 = a2 * a76;
  a76 = a8 + a76;
  res[0][2] = a76;
  a40 = cd_splat(2.0) * a40;
  a40 = a51 + a40;
  a76 = cd_splat(2.0) * a87;
  a40 = a40 + a76;
  a76 = a55 * a55;
  a76 = a76 * a124;
  a153 = a122 * a76;
  a153 = a120 + a153;
  a76 = a76 * a127;
  a153 = a153 + a76;
  a76 = a64 * a64;
  a76 = a124 * a76;
  a9 = a122 * a76;
  a153 = a153 + a9;
  a76 = a127 * a76;
  a153 = a153 + a76;
  a76 = a153 + a123;
  a9 = a116 * a116;
  a171 = a132 * a9;
  a161 = a131 * a171;
  a161 = a129 + a161;
  a171 = a171 * a137;
  a161 = a161 + a171;
  a171 = a162 * a162;
  a146 = a132 * a171;
  a166 = a131 * a146;
  a161 = a161 + a166;
  a146 = a137 * a146;
  a161 = a161 + a146;
  a9 = a9 * a138;
  a161 = a161 + a9;
  a171 = a171 * a138;
  a161 = a161 + a171;
  a171 = a124 * a64;
  a9 = a126 * a171;
  a146 = a144 * a9;
  a166 = cd_splat(2.0) * a146;
  a161 = a161 - a166;
  a166 = a55 * a124;
  a33 = a121 * a166;
  a118 = a144 * a33;
  a37 = cd_splat(2.0) * a118;
  a161 = a161 + a37;
  a166 = a126 * a166;
  a37 = a154 * a166;
  a167 = cd_splat(2.0) * a37;
  a161 = a161 + a167;
  a171 = a121 * a171;
  a167 = a154 * a171;
  a24 = cd_splat(2.0) * a167;
  a161 = a161 + a24;
  a161 = a161 + a153;
  a161 = a161 + a145;
  a24 = a161 * a76;
  a118 = a118 - a146;
  a118 = a118 + a37;
  a118 = a118 + a167;
  a118 = a118 + a153;
  a153 = a118 * a118;
  a24 = a24 - a153;
  a76 = a76 / a24;
  a153 = a116 * a136;
  a153 = a153 * a28;
  a153 = a153 * a132;
  a116 = a116 * a143;
  a153 = a153 - a116;
  a116 = cd_splat(2.0) * a55;
  a116 = a116 * a121;
  a116 = a116 * a34;
  a116 = a116 * a124;
  a116 = a116 * a162;
  a116 = a116 * a87;
  a116 = a116 * a4;
  a153 = a153 + a116;
  a116 = a55 * a121;
  a116 = a116 * a34;
  a116 = a116 * a124;
  a116 = a116 * a162;
  a167 = a4 * a4;
  a116 = a116 * a167;
  a153 = a153 + a116;
  a116 = a55 * a126;
  a37 = a116 * a28;
  a37 = a37 * a124;
  a153 = a153 + a37;
  a37 = a130 * a162;
  a153 = a153 + a37;
  a37 = a147 * a162;
  a153 = a153 + a37;
  a37 = a148 * a64;
  a153 = a153 + a37;
  a37 = a149 * a64;
  a153 = a153 + a37;
  a162 = a150 * a162;
  a153 = a153 + a162;
  a162 = a144 * a79;
  a153 = a153 - a162;
  a162 = a87 * a4;
  a162 = cd_splat(2.0) * a162;
  a37 = a162 * a9;
  a37 = a37 * a154;
  a153 = a153 - a37;
  a37 = a9 * a154;
  a37 = a37 * a167;
  a153 = a153 - a37;
  a167 = a144 * a167;
  a37 = a166 * a167;
  a153 = a153 - a37;
  a162 = a144 * a162;
  a37 = a166 * a162;
  a153 = a153 - a37;
  a167 = a171 * a167;
  a153 = a153 - a167;
  a162 = a171 * a162;
  a153 = a153 - a162;
  a55 = a55 * a47;
  a153 = a153 - a55;
  a162 = a139 * a87;
  a153 = a153 + a162;
  a153 = a125 - a153;
  a115 = a115 * a18;
  a12 = a12 * a156;
  a115 = a115 - a12;
  a153 = a153 - a115;
  a76 = a76 * a153;
  a118 = a118 / a24;
  a116 = a116 * a50;
  a115 = a64 * a151;
  a116 = a116 + a115;
  a64 = a64 * a152;
  a116 = a116 + a64;
  a64 = a87 * a87;
  a154 = a154 * a64;
  a9 = a154 * a9;
  a116 = a116 + a9;
  a154 = a154 * a33;
  a116 = a116 - a154;
  a144 = a144 * a64;
  a166 = a166 * a144;
  a116 = a116 + a166;
  a171 = a171 * a144;
  a116 = a116 + a171;
  a116 = a116 - a55;
  a55 = a38 * a4;
  a116 = a116 + a55;
  a116 = a41 - a116;
  a105 = a105 * a18;
  a141 = a141 * a156;
  a105 = a105 - a141;
  a116 = a116 - a105;
  a105 = a118 * a116;
  a76 = a76 - a105;
  a105 = a1 * a76;
  a105 = a51 + a105;
  a40 = a40 + a105;
  a40 = a2 * a40;
  a40 = a32 + a40;
  res[0][3] = a40;
  a142 = cd_splat(2.0) * a142;
  a142 = a53 + a142;
  a40 = cd_splat(2.0) * a4;
  a142 = a142 + a40;
  a161 = a161 / a24;
  a161 = a161 * a116;
  a118 = a118 * a153;
  a161 = a161 - a118;
  a118 = a1 * a161;
  a118 = a53 + a118;
  a142 = a142 + a118;
  a142 = a2 * a142;
  a142 = a36 + a142;
  res[0][4] = a142;
  a165 = cd_splat(2.0) * a165;
  a111 = a111 + a165;
  a173 = cd_splat(2.0) * a173;
  a111 = a111 + a173;
  a81 = a1 * a81;
  a0 = a0 + a81;
  a49 = a1 * a49;
  a8 = a8 + a49;
  a49 = cd_vcos(a8);
  a81 = a49 * a10;
  a8 = cd_vsin(a8);
  a173 = a8 * a13;
  a81 = a81 - a173;
  a173 = a0 + a81;
  a173 = a173 - a15;
  a173 = a7 * a173;
  a158 = a1 * a158;
  a17 = a17 + a158;
  a10 = a8 * a10;
  a13 = a49 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a173 = a173 + a13;
  a13 = -a173;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a173;
  a173 = a44 * a10;
  a173 = a57 - a173;
  a173 = a7 * a173;
  a20 = a44 * a81;
  a20 = a61 + a20;
  a20 = a16 * a20;
  a173 = a173 + a20;
  a22 = a22 * a173;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a87 = a1 * a87;
  a32 = a32 + a87;
  a87 = cd_vcos(a32);
  a29 = a87 * a34;
  a1 = a1 * a4;
  a36 = a36 + a1;
  a36 = a32 + a36;
  a1 = cd_vcos(a36);
  a4 = a1 * a39;
  a21 = a29 + a4;
  a31 = a31 + a21;
  a22 = a49 * a43;
  a173 = a8 * a45;
  a22 = a22 - a173;
  a173 = a0 + a22;
  a31 = a31 - a173;
  a31 = a30 * a31;
  a32 = cd_vsin(a32);
  a173 = a34 * a32;
  a36 = cd_vsin(a36);
  a39 = a39 * a36;
  a20 = a173 + a39;
  a158 = a20 * a105;
  a15 = a39 * a118;
  a158 = a158 + a15;
  a43 = a8 * a43;
  a45 = a49 * a45;
  a43 = a43 + a45;
  a45 = a44 * a43;
  a45 = a57 - a45;
  a158 = a158 + a45;
  a158 = a46 * a158;
  a31 = a31 - a158;
  a5 = a5 + a31;
  a158 = a49 * a52;
  a45 = a8 * a56;
  a158 = a158 - a45;
  a0 = a0 + a158;
  a0 = a0 - a58;
  a58 = a0 * a0;
  a8 = a8 * a52;
  a49 = a49 * a56;
  a8 = a8 + a49;
  a49 = a17 + a8;
  a49 = a49 - a62;
  a62 = a49 * a49;
  a58 = a58 + a62;
  a63 = a58 - a63;
  a63 = a63 - a65;
  a63 = a63 / a66;
  a66 = a60 * a63;
  a66 = a59 + a66;
  a65 = a66 * a0;
  a63 = a63 * a63;
  a70 = a70 - a63;
  a70 = cd_vsqrt(a70);
  a69 = a69 * a70;
  a69 = a60 * a69;
  a70 = a69 * a49;
  a65 = a65 + a70;
  a65 = a65 / a58;
  a70 = a59 * a65;
  a70 = a0 - a70;
  a66 = a66 * a49;
  a69 = a69 * a0;
  a66 = a66 - a69;
  a66 = a66 / a58;
  a58 = a59 * a66;
  a69 = a49 - a58;
  a63 = a69 * a0;
  a62 = a49 * a70;
  a63 = a63 - a62;
  a62 = a70 / a63;
  a75 = a65 * a75;
  a75 = a75 * a28;
  a75 = a75 * a77;
  a80 = a65 * a80;
  a75 = a75 - a80;
  a80 = a70 / a60;
  a56 = cd_splat(2.0) * a80;
  a56 = a56 * a83;
  a56 = a56 * a59;
  a56 = a56 * a84;
  a56 = a56 * a66;
  a52 = a44 * a8;
  a57 = a57 - a52;
  a52 = a62 * a57;
  a45 = a69 / a63;
  a15 = a44 * a158;
  a15 = a61 + a15;
  a165 = a45 * a15;
  a52 = a52 + a165;
  a56 = a56 * a52;
  a0 = a0 / a63;
  a57 = a0 * a57;
  a49 = a49 / a63;
  a15 = a49 * a15;
  a57 = a57 + a15;
  a56 = a56 * a57;
  a75 = a75 - a56;
  a56 = a80 * a83;
  a56 = a56 * a59;
  a56 = a56 * a84;
  a56 = a56 * a66;
  a15 = a57 * a57;
  a56 = a56 * a15;
  a75 = a75 + a56;
  a56 = a80 * a82;
  a63 = a56 * a28;
  a63 = a63 * a84;
  a75 = a75 + a63;
  a89 = a89 * a66;
  a75 = a75 + a89;
  a90 = a90 * a66;
  a75 = a75 + a90;
  a60 = a69 / a60;
  a91 = a91 * a60;
  a75 = a75 + a91;
  a93 = a93 * a60;
  a75 = a75 + a93;
  a94 = a94 * a66;
  a75 = a75 + a94;
  a59 = a65 * a59;
  a96 = a59 * a96;
  a75 = a75 - a96;
  a96 = a52 * a57;
  a96 = -a96;
  a96 = cd_splat(2.0) * a96;
  a94 = a84 * a60;
  a93 = a82 * a94;
  a91 = a96 * a93;
  a91 = a91 * a58;
  a75 = a75 - a91;
  a91 = a93 * a58;
  a91 = a91 * a15;
  a75 = a75 - a91;
  a91 = a80 * a84;
  a82 = a82 * a91;
  a90 = a59 * a15;
  a89 = a82 * a90;
  a75 = a75 - a89;
  a89 = a59 * a96;
  a63 = a82 * a89;
  a75 = a75 - a63;
  a94 = a83 * a94;
  a90 = a94 * a90;
  a75 = a75 - a90;
  a89 = a94 * a89;
  a75 = a75 - a89;
  a103 = a80 * a103;
  a75 = a75 - a103;
  a104 = a104 * a52;
  a75 = a75 + a104;
  a74 = a74 - a75;
  a75 = a62 * a74;
  a56 = a56 * a107;
  a108 = a60 * a108;
  a56 = a56 + a108;
  a109 = a60 * a109;
  a56 = a56 + a109;
  a52 = a52 * a52;
  a109 = a58 * a52;
  a108 = a109 * a93;
  a56 = a56 + a108;
  a83 = a83 * a91;
  a91 = a109 * a83;
  a56 = a56 - a91;
  a91 = a59 * a52;
  a108 = a82 * a91;
  a56 = a56 + a108;
  a108 = a94 * a91;
  a56 = a56 + a108;
  a56 = a56 - a103;
  a102 = a102 * a57;
  a56 = a56 - a102;
  a106 = a106 - a56;
  a56 = a0 * a106;
  a75 = a75 - a56;
  a65 = a65 * a65;
  a56 = a77 * a65;
  a102 = a78 * a56;
  a85 = a85 + a102;
  a56 = a56 * a114;
  a85 = a85 + a56;
  a66 = a66 * a66;
  a77 = a77 * a66;
  a78 = a78 * a77;
  a85 = a85 + a78;
  a114 = a114 * a77;
  a85 = a85 + a114;
  a65 = a65 * a112;
  a85 = a85 + a65;
  a66 = a66 * a112;
  a85 = a85 + a66;
  a93 = a59 * a93;
  a66 = cd_splat(2.0) * a93;
  a85 = a85 - a66;
  a59 = a59 * a83;
  a83 = cd_splat(2.0) * a59;
  a85 = a85 + a83;
  a82 = a58 * a82;
  a83 = cd_splat(2.0) * a82;
  a85 = a85 + a83;
  a58 = a58 * a94;
  a94 = cd_splat(2.0) * a58;
  a85 = a85 + a94;
  a80 = a80 * a80;
  a80 = a80 * a84;
  a94 = a100 * a80;
  a98 = a98 + a94;
  a80 = a80 * a68;
  a98 = a98 + a80;
  a60 = a60 * a60;
  a84 = a84 * a60;
  a100 = a100 * a84;
  a98 = a98 + a100;
  a68 = a68 * a84;
  a98 = a98 + a68;
  a85 = a85 + a98;
  a85 = a85 + a92;
  a92 = a62 * a85;
  a59 = a59 - a93;
  a59 = a59 + a82;
  a59 = a59 + a58;
  a59 = a59 + a98;
  a58 = a0 * a59;
  a92 = a92 - a58;
  a58 = a92 * a62;
  a82 = a62 * a59;
  a98 = a98 + a99;
  a99 = a0 * a98;
  a82 = a82 - a99;
  a99 = a82 * a0;
  a58 = a58 - a99;
  a99 = a70 * a96;
  a93 = a70 * a52;
  a99 = a99 + a93;
  a70 = a70 * a15;
  a99 = a99 + a70;
  a99 = a99 + a91;
  a91 = a44 * a44;
  a70 = a91 * a158;
  a99 = a99 - a70;
  a70 = a58 * a99;
  a92 = a92 * a45;
  a82 = a82 * a49;
  a92 = a92 - a82;
  a96 = a96 * a69;
  a96 = a96 + a109;
  a52 = a69 * a52;
  a96 = a96 + a52;
  a69 = a69 * a15;
  a96 = a96 + a69;
  a91 = a91 * a8;
  a96 = a96 - a91;
  a91 = a92 * a96;
  a70 = a70 + a91;
  a75 = a75 - a70;
  a5 = a5 + a75;
  a70 = a27 + a58;
  a91 = a5 / a70;
  a85 = a45 * a85;
  a69 = a49 * a59;
  a85 = a85 - a69;
  a62 = a85 * a62;
  a59 = a45 * a59;
  a98 = a49 * a98;
  a59 = a59 - a98;
  a0 = a59 * a0;
  a62 = a62 - a0;
  a0 = a62 / a70;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a67 = a67 + a16;
  a67 = a67 + a88;
  a86 = a86 + a20;
  a17 = a17 + a43;
  a86 = a86 - a17;
  a30 = a30 * a86;
  a86 = a21 * a105;
  a17 = a4 * a118;
  a86 = a86 + a17;
  a44 = a44 * a22;
  a61 = a61 + a44;
  a86 = a86 - a61;
  a46 = a46 * a86;
  a30 = a30 + a46;
  a67 = a67 + a30;
  a74 = a45 * a74;
  a106 = a49 * a106;
  a74 = a74 - a106;
  a99 = a62 * a99;
  a85 = a85 * a45;
  a59 = a59 * a49;
  a85 = a85 - a59;
  a96 = a85 * a96;
  a99 = a99 + a96;
  a74 = a74 - a99;
  a67 = a67 + a74;
  a99 = a0 * a5;
  a67 = a67 - a99;
  a27 = a27 + a85;
  a99 = a0 * a0;
  a99 = a99 * a70;
  a27 = a27 - a99;
  a99 = a67 / a27;
  a85 = a158 * a85;
  a92 = a8 * a92;
  a85 = a85 - a92;
  a62 = a158 * a62;
  a58 = a8 * a58;
  a62 = a62 - a58;
  a58 = a62 / a70;
  a92 = a58 * a0;
  a92 = a92 * a70;
  a92 = a85 - a92;
  a92 = a92 / a27;
  a81 = a81 * a6;
  a81 = cd_vif0(a13, a81);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a81 = a81 - a13;
  a95 = a95 + a81;
  a22 = a22 * a30;
  a43 = a43 * a31;
  a22 = a22 - a43;
  a95 = a95 + a22;
  a74 = a158 * a74;
  a75 = a8 * a75;
  a74 = a74 - a75;
  a95 = a95 + a74;
  a5 = a58 * a5;
  a67 = a92 * a67;
  a5 = a5 + a67;
  a95 = a95 - a5;
  a85 = a85 * a158;
  a62 = a62 * a8;
  a85 = a85 - a62;
  a26 = a26 + a85;
  a85 = a58 * a58;
  a85 = a85 * a70;
  a70 = a92 * a92;
  a70 = a70 * a27;
  a85 = a85 + a70;
  a26 = a26 - a85;
  a95 = a95 / a26;
  a92 = a92 * a95;
  a99 = a99 - a92;
  a0 = a0 * a99;
  a58 = a58 * a95;
  a0 = a0 + a58;
  a91 = a91 - a0;
  a111 = a111 + a91;
  a111 = a2 * a111;
  a3 = a3 + a111;
  res[0][5] = a3;
  a157 = cd_splat(2.0) * a157;
  a97 = a97 + a157;
  a19 = cd_splat(2.0) * a19;
  a97 = a97 + a19;
  a97 = a97 + a99;
  a97 = a2 * a97;
  a25 = a25 + a97;
  res[0][6] = a25;
  a71 = cd_splat(2.0) * a71;
  a11 = a11 + a71;
  a163 = cd_splat(2.0) * a163;
  a11 = a11 + a163;
  a11 = a11 + a95;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][7] = a23;
  a155 = cd_splat(2.0) * a155;
  a128 = a128 + a155;
  a76 = cd_splat(2.0) * a76;
  a128 = a128 + a76;
  a76 = a1 * a1;
  a76 = a76 * a124;
  a155 = a122 * a76;
  a120 = a120 + a155;
  a76 = a76 * a127;
  a120 = a120 + a76;
  a76 = a36 * a36;
  a76 = a124 * a76;
  a122 = a122 * a76;
  a120 = a120 + a122;
  a127 = a127 * a76;
  a120 = a120 + a127;
  a123 = a120 + a123;
  a127 = a87 * a87;
  a76 = a132 * a127;
  a122 = a131 * a76;
  a129 = a129 + a122;
  a76 = a76 * a137;
  a129 = a129 + a76;
  a76 = a32 * a32;
  a122 = a132 * a76;
  a131 = a131 * a122;
  a129 = a129 + a131;
  a137 = a137 * a122;
  a129 = a129 + a137;
  a127 = a127 * a138;
  a129 = a129 + a127;
  a76 = a76 * a138;
  a129 = a129 + a76;
  a76 = a124 * a36;
  a138 = a126 * a76;
  a127 = a29 * a138;
  a137 = cd_splat(2.0) * a127;
  a129 = a129 - a137;
  a137 = a1 * a124;
  a122 = a121 * a137;
  a131 = a29 * a122;
  a155 = cd_splat(2.0) * a131;
  a129 = a129 + a155;
  a137 = a126 * a137;
  a155 = a173 * a137;
  a23 = cd_splat(2.0) * a155;
  a129 = a129 + a23;
  a76 = a121 * a76;
  a23 = a173 * a76;
  a11 = cd_splat(2.0) * a23;
  a129 = a129 + a11;
  a129 = a129 + a120;
  a129 = a129 + a145;
  a145 = a129 * a123;
  a131 = a131 - a127;
  a131 = a131 + a155;
  a131 = a131 + a23;
  a131 = a131 + a120;
  a120 = a131 * a131;
  a145 = a145 - a120;
  a123 = a123 / a145;
  a136 = a87 * a136;
  a136 = a136 * a28;
  a136 = a136 * a132;
  a87 = a87 * a143;
  a136 = a136 - a87;
  a87 = cd_splat(2.0) * a1;
  a87 = a87 * a121;
  a87 = a87 * a34;
  a87 = a87 * a124;
  a87 = a87 * a32;
  a87 = a87 * a105;
  a87 = a87 * a118;
  a136 = a136 + a87;
  a121 = a1 * a121;
  a121 = a121 * a34;
  a121 = a121 * a124;
  a121 = a121 * a32;
  a34 = a118 * a118;
  a121 = a121 * a34;
  a136 = a136 + a121;
  a126 = a1 * a126;
  a28 = a126 * a28;
  a28 = a28 * a124;
  a136 = a136 + a28;
  a130 = a130 * a32;
  a136 = a136 + a130;
  a147 = a147 * a32;
  a136 = a136 + a147;
  a148 = a148 * a36;
  a136 = a136 + a148;
  a149 = a149 * a36;
  a136 = a136 + a149;
  a150 = a150 * a32;
  a136 = a136 + a150;
  a79 = a29 * a79;
  a136 = a136 - a79;
  a79 = a105 * a118;
  a79 = cd_splat(2.0) * a79;
  a150 = a79 * a138;
  a150 = a150 * a173;
  a136 = a136 - a150;
  a150 = a138 * a173;
  a150 = a150 * a34;
  a136 = a136 - a150;
  a34 = a29 * a34;
  a150 = a137 * a34;
  a136 = a136 - a150;
  a79 = a29 * a79;
  a150 = a137 * a79;
  a136 = a136 - a150;
  a34 = a76 * a34;
  a136 = a136 - a34;
  a79 = a76 * a79;
  a136 = a136 - a79;
  a1 = a1 * a47;
  a136 = a136 - a1;
  a139 = a139 * a105;
  a136 = a136 + a139;
  a125 = a125 - a136;
  a21 = a21 * a30;
  a20 = a20 * a31;
  a21 = a21 - a20;
  a125 = a125 - a21;
  a123 = a123 * a125;
  a131 = a131 / a145;
  a126 = a126 * a50;
  a151 = a36 * a151;
  a126 = a126 + a151;
  a36 = a36 * a152;
  a126 = a126 + a36;
  a105 = a105 * a105;
  a173 = a173 * a105;
  a138 = a173 * a138;
  a126 = a126 + a138;
  a173 = a173 * a122;
  a126 = a126 - a173;
  a29 = a29 * a105;
  a137 = a137 * a29;
  a126 = a126 + a137;
  a76 = a76 * a29;
  a126 = a126 + a76;
  a126 = a126 - a1;
  a38 = a38 * a118;
  a126 = a126 + a38;
  a41 = a41 - a126;
  a4 = a4 * a30;
  a39 = a39 * a31;
  a4 = a4 - a39;
  a41 = a41 - a4;
  a4 = a131 * a41;
  a123 = a123 - a4;
  a128 = a128 + a123;
  a128 = a2 * a128;
  a51 = a51 + a128;
  res[0][8] = a51;
  a48 = cd_splat(2.0) * a48;
  a135 = a135 + a48;
  a161 = cd_splat(2.0) * a161;
  a135 = a135 + a161;
  a129 = a129 / a145;
  a129 = a129 * a41;
  a131 = a131 * a125;
  a129 = a129 - a131;
  a135 = a135 + a129;
  a2 = a2 * a135;
  a53 = a53 + a2;
  res[0][9] = a53;
}
static void two_arm_bar_FR_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51;
  a0 = arg[3][14];
  a1 = arg[3][0];
  a2 = arg[0][3];
  a3 = cd_vcos(a2);
  a4 = arg[3][2];
  a3 = a3 * a4;
  a5 = arg[0][4];
  a5 = a2 + a5;
  a6 = cd_vcos(a5);
  a7 = arg[3][3];
  a6 = a6 * a7;
  a3 = a3 + a6;
  a1 = a1 + a3;
  a8 = arg[0][0];
  a9 = arg[0][2];
  a10 = cd_vcos(a9);
  a11 = arg[3][12];
  a12 = a10 * a11;
  a9 = cd_vsin(a9);
  a13 = arg[3][13];
  a14 = a9 * a13;
  a12 = a12 - a14;
  a14 = a8 + a12;
  a1 = a1 - a14;
  a1 = a0 * a1;
  a14 = arg[3][15];
  a2 = cd_vsin(a2);
  a4 = a4 * a2;
  a5 = cd_vsin(a5);
  a7 = a7 * a5;
  a4 = a4 + a7;
  a5 = arg[0][8];
  a2 = a4 * a5;
  a15 = arg[0][9];
  a7 = a7 * a15;
  a2 = a2 + a7;
  a7 = arg[0][5];
  a16 = arg[0][7];
  a11 = a9 * a11;
  a13 = a10 * a13;
  a11 = a11 + a13;
  a13 = a16 * a11;
  a13 = a7 - a13;
  a2 = a2 + a13;
  a2 = a14 * a2;
  a1 = a1 - a2;
  res[0][0] = a1;
  a2 = arg[3][1];
  a2 = a2 + a4;
  a4 = arg[0][1];
  a13 = a4 + a11;
  a2 = a2 - a13;
  a0 = a0 * a2;
  a3 = a3 * a5;
  a6 = a6 * a15;
  a3 = a3 + a6;
  a6 = arg[0][6];
  a15 = a16 * a12;
  a15 = a6 + a15;
  a3 = a3 - a15;
  a14 = a14 * a3;
  a0 = a0 + a14;
  res[0][1] = a0;
  a14 = arg[3][33];
  a3 = a10 * a14;
  a15 = arg[3][34];
  a5 = a9 * a15;
  a3 = a3 - a5;
  a5 = a8 + a3;
  a2 = arg[3][21];
  a5 = a5 - a2;
  a2 = arg[3][23];
  a13 = arg[3][24];
  a17 = a5 * a5;
  a14 = a9 * a14;
  a15 = a10 * a15;
  a14 = a14 + a15;
  a15 = a4 + a14;
  a18 = arg[3][22];
  a15 = a15 - a18;
  a18 = a15 * a15;
  a17 = a17 + a18;
  a18 = a2 * a2;
  a19 = a17 - a18;
  a20 = a13 * a13;
  a19 = a19 - a20;
  a20 = cd_splat(2.0) * a2;
  a20 = a20 * a13;
  a19 = a19 / a20;
  a20 = a13 * a19;
  a20 = a2 + a20;
  a21 = a20 * a5;
  a22 = arg[3][37];
  a23 = cd_splat(1.0);
  a19 = a19 * a19;
  a23 = a23 - a19;
  a23 = cd_vsqrt(a23);
  a22 = a22 * a23;
  a22 = a13 * a22;
  a23 = a22 * a15;
  a21 = a21 + a23;
  a21 = a21 / a17;
  a23 = a2 * a21;
  a23 = a5 - a23;
  a20 = a20 * a15;
  a22 = a22 * a5;
  a20 = a20 - a22;
  a20 = a20 / a17;
  a17 = a2 * a20;
  a22 = a15 - a17;
  a19 = a22 * a5;
  a24 = a15 * a23;
  a19 = a19 - a24;
  a24 = a23 / a19;
  a25 = arg[1][2];
  a26 = arg[3][30];
  a27 = a21 * a26;
  a28 = arg[3][44];
  a27 = a27 * a28;
  a29 = arg[3][25];
  a27 = a27 * a29;
  a30 = arg[3][29];
  a31 = arg[3][45];
  a32 = a31 * a29;
  a32 = a30 * a32;
  a32 = a21 * a32;
  a27 = a27 - a32;
  a32 = a23 / a13;
  a33 = cd_splat(2.0) * a32;
  a34 = arg[3][31];
  a33 = a33 * a34;
  a33 = a33 * a2;
  a35 = arg[3][26];
  a33 = a33 * a35;
  a33 = a33 * a20;
  a36 = a16 * a14;
  a36 = a7 - a36;
  a37 = a24 * a36;
  a38 = a22 / a19;
  a39 = a16 * a3;
  a39 = a6 + a39;
  a40 = a38 * a39;
  a37 = a37 + a40;
  a33 = a33 * a37;
  a5 = a5 / a19;
  a36 = a5 * a36;
  a15 = a15 / a19;
  a39 = a15 * a39;
  a36 = a36 + a39;
  a33 = a33 * a36;
  a27 = a27 - a33;
  a33 = a32 * a34;
  a33 = a33 * a2;
  a33 = a33 * a35;
  a33 = a33 * a20;
  a39 = a36 * a36;
  a33 = a33 * a39;
  a27 = a27 + a33;
  a33 = arg[3][32];
  a19 = a32 * a33;
  a40 = a19 * a28;
  a40 = a40 * a35;
  a27 = a27 + a40;
  a40 = a30 * a28;
  a40 = a40 * a29;
  a40 = a40 * a20;
  a27 = a27 + a40;
  a40 = a26 * a31;
  a40 = a40 * a29;
  a40 = a40 * a20;
  a27 = a27 + a40;
  a40 = a34 * a28;
  a40 = a40 * a35;
  a13 = a22 / a13;
  a40 = a40 * a13;
  a27 = a27 + a40;
  a40 = a33 * a31;
  a40 = a40 * a35;
  a40 = a40 * a13;
  a27 = a27 + a40;
  a40 = a28 * a2;
  a40 = a40 * a35;
  a40 = a40 * a20;
  a27 = a27 + a40;
  a2 = a21 * a2;
  a40 = a31 * a35;
  a41 = a2 * a40;
  a27 = a27 - a41;
  a41 = a37 * a36;
  a41 = -a41;
  a41 = cd_splat(2.0) * a41;
  a42 = a35 * a13;
  a43 = a33 * a42;
  a44 = a41 * a43;
  a44 = a44 * a17;
  a27 = a27 - a44;
  a44 = a43 * a17;
  a44 = a44 * a39;
  a27 = a27 - a44;
  a44 = a32 * a35;
  a45 = a33 * a44;
  a46 = a2 * a39;
  a47 = a45 * a46;
  a27 = a27 - a47;
  a47 = a2 * a41;
  a48 = a45 * a47;
  a27 = a27 - a48;
  a42 = a34 * a42;
  a46 = a42 * a46;
  a27 = a27 - a46;
  a47 = a42 * a47;
  a27 = a27 - a47;
  a47 = a34 * a40;
  a47 = a32 * a47;
  a27 = a27 - a47;
  a46 = arg[3][38];
  a46 = a46 * a37;
  a27 = a27 + a46;
  a25 = a25 - a27;
  a27 = arg[3][27];
  a30 = a30 * a30;
  a21 = a21 * a21;
  a46 = a29 * a21;
  a48 = a30 * a46;
  a27 = a27 + a48;
  a26 = a26 * a26;
  a46 = a46 * a26;
  a27 = a27 + a46;
  a20 = a20 * a20;
  a29 = a29 * a20;
  a30 = a30 * a29;
  a27 = a27 + a30;
  a26 = a26 * a29;
  a27 = a27 + a26;
  a18 = a18 * a35;
  a21 = a21 * a18;
  a27 = a27 + a21;
  a20 = a20 * a18;
  a27 = a27 + a20;
  a20 = a2 * a43;
  a18 = cd_splat(2.0) * a20;
  a27 = a27 - a18;
  a44 = a34 * a44;
  a18 = a2 * a44;
  a21 = cd_splat(2.0) * a18;
  a27 = a27 + a21;
  a21 = a17 * a45;
  a26 = cd_splat(2.0) * a21;
  a27 = a27 + a26;
  a26 = a17 * a42;
  a29 = cd_splat(2.0) * a26;
  a27 = a27 + a29;
  a29 = arg[3][28];
  a30 = a34 * a34;
  a32 = a32 * a32;
  a32 = a32 * a35;
  a46 = a30 * a32;
  a29 = a29 + a46;
  a46 = a33 * a33;
  a32 = a32 * a46;
  a29 = a29 + a32;
  a32 = a13 * a13;
  a32 = a35 * a32;
  a30 = a30 * a32;
  a29 = a29 + a30;
  a46 = a46 * a32;
  a29 = a29 + a46;
  a27 = a27 + a29;
  a46 = arg[3][40];
  a27 = a27 + a46;
  a46 = arg[2][0];
  a32 = cd_splat(0.0);
  a30 = arg[4][0];
  a48 = arg[4][4];
  a49 = a10 * a48;
  a50 = arg[4][5];
  a51 = a9 * a50;
  a49 = a49 - a51;
  a8 = a8 + a49;
  a51 = arg[4][2];
  a8 = a8 - a51;
  a8 = a30 * a8;
  a51 = arg[4][1];
  a9 = a9 * a48;
  a10 = a10 * a50;
  a9 = a9 + a10;
  a4 = a4 + a9;
  a10 = arg[4][3];
  a4 = a4 - a10;
  a4 = a51 * a4;
  a8 = a8 + a4;
  a4 = -a8;
  a4 = cd_b2d(a32 < a4);
  a10 = arg[4][6];
  a10 = a10 * a8;
  a8 = arg[4][7];
  a50 = a16 * a9;
  a7 = a7 - a50;
  a7 = a30 * a7;
  a50 = a16 * a49;
  a6 = a6 + a50;
  a6 = a51 * a6;
  a7 = a7 + a6;
  a8 = a8 * a7;
  a10 = a10 + a8;
  a10 = -a10;
  a32 = cd_vfmax(a32, a10);
  a30 = a32 * a30;
  a10 = cd_vif0(a4, a30);
  a46 = a46 + a10;
  a10 = arg[3][42];
  a8 = a10 * a28;
  a46 = a46 + a8;
  a46 = a46 + a1;
  a8 = a24 * a25;
  a7 = arg[1][3];
  a28 = a28 * a35;
  a19 = a19 * a28;
  a34 = a34 * a28;
  a34 = a13 * a34;
  a19 = a19 + a34;
  a33 = a33 * a40;
  a13 = a13 * a33;
  a19 = a19 + a13;
  a37 = a37 * a37;
  a17 = a17 * a37;
  a43 = a17 * a43;
  a19 = a19 + a43;
  a44 = a17 * a44;
  a19 = a19 - a44;
  a2 = a2 * a37;
  a45 = a45 * a2;
  a19 = a19 + a45;
  a42 = a42 * a2;
  a19 = a19 + a42;
  a19 = a19 - a47;
  a47 = arg[3][39];
  a47 = a47 * a36;
  a19 = a19 - a47;
  a7 = a7 - a19;
  a19 = a5 * a7;
  a8 = a8 - a19;
  a19 = a24 * a27;
  a18 = a18 - a20;
  a18 = a18 + a21;
  a18 = a18 + a26;
  a18 = a18 + a29;
  a26 = a5 * a18;
  a19 = a19 - a26;
  a26 = a19 * a24;
  a21 = a24 * a18;
  a20 = arg[3][41];
  a29 = a29 + a20;
  a20 = a5 * a29;
  a21 = a21 - a20;
  a20 = a21 * a5;
  a26 = a26 - a20;
  a20 = a23 * a41;
  a47 = a23 * a37;
  a20 = a20 + a47;
  a23 = a23 * a39;
  a20 = a20 + a23;
  a20 = a20 + a2;
  a16 = a16 * a16;
  a2 = a16 * a3;
  a23 = a20 - a2;
  a47 = a26 * a23;
  a19 = a19 * a38;
  a21 = a21 * a15;
  a19 = a19 - a21;
  a41 = a41 * a22;
  a41 = a41 + a17;
  a37 = a22 * a37;
  a41 = a41 + a37;
  a22 = a22 * a39;
  a41 = a41 + a22;
  a16 = a16 * a14;
  a22 = a41 - a16;
  a39 = a19 * a22;
  a47 = a47 + a39;
  a8 = a8 - a47;
  a46 = a46 + a8;
  a47 = a10 + a26;
  a39 = a46 / a47;
  a37 = a38 * a27;
  a17 = a15 * a18;
  a37 = a37 - a17;
  a17 = a37 * a24;
  a21 = a38 * a18;
  a36 = a15 * a29;
  a21 = a21 - a36;
  a36 = a21 * a5;
  a17 = a17 - a36;
  a36 = a17 / a47;
  a42 = arg[2][1];
  a32 = a32 * a51;
  a51 = cd_vif0(a4, a32);
  a42 = a42 + a51;
  a31 = a10 * a31;
  a42 = a42 + a31;
  a42 = a42 + a0;
  a31 = a38 * a25;
  a51 = a15 * a7;
  a31 = a31 - a51;
  a23 = a17 * a23;
  a37 = a37 * a38;
  a21 = a21 * a15;
  a37 = a37 - a21;
  a22 = a37 * a22;
  a23 = a23 + a22;
  a31 = a31 - a23;
  a42 = a42 + a31;
  a23 = a36 * a46;
  a42 = a42 - a23;
  a10 = a10 + a37;
  a23 = a36 * a36;
  a23 = a23 * a47;
  a10 = a10 - a23;
  a23 = a42 / a10;
  a37 = a3 * a37;
  a19 = a14 * a19;
  a37 = a37 - a19;
  a17 = a3 * a17;
  a26 = a14 * a26;
  a17 = a17 - a26;
  a26 = a17 / a47;
  a19 = a26 * a36;
  a19 = a19 * a47;
  a19 = a37 - a19;
  a19 = a19 / a10;
  a22 = arg[2][2];
  a49 = a49 * a32;
  a49 = cd_vif0(a4, a49);
  a9 = a9 * a30;
  a4 = cd_vif0(a4, a9);
  a49 = a49 - a4;
  a22 = a22 + a49;
  a12 = a12 * a0;
  a11 = a11 * a1;
  a12 = a12 - a11;
  a22 = a22 + a12;
  a31 = a3 * a31;
  a8 = a14 * a8;
  a31 = a31 - a8;
  a22 = a22 + a31;
  a46 = a26 * a46;
  a42 = a19 * a42;
  a46 = a46 + a42;
  a22 = a22 - a46;
  a46 = arg[3][43];
  a37 = a37 * a3;
  a17 = a17 * a14;
  a37 = a37 - a17;
  a46 = a46 + a37;
  a37 = a26 * a26;
  a37 = a37 * a47;
  a47 = a19 * a19;
  a47 = a47 * a10;
  a37 = a37 + a47;
  a46 = a46 - a37;
  a22 = a22 / a46;
  a19 = a19 * a22;
  a23 = a23 - a19;
  a36 = a36 * a23;
  a26 = a26 * a22;
  a36 = a36 + a26;
  a39 = a39 - a36;
  a14 = a14 * a22;
  a39 = a39 - a14;
  a39 = a39 - a2;
  a39 = a39 + a20;
  a20 = a24 * a39;
  a3 = a3 * a22;
  a23 = a23 + a3;
  a23 = a23 - a16;
  a23 = a23 + a41;
  a41 = a38 * a23;
  a20 = a20 + a41;
  a27 = a27 * a20;
  a39 = a5 * a39;
  a23 = a15 * a23;
  a39 = a39 + a23;
  a23 = a18 * a39;
  a27 = a27 - a23;
  a25 = a25 - a27;
  a24 = a24 * a25;
  a18 = a18 * a20;
  a29 = a29 * a39;
  a18 = a18 - a29;
  a7 = a7 - a18;
  a5 = a5 * a7;
  a24 = a24 - a5;
  res[0][2] = a24;
  a38 = a38 * a25;
  a15 = a15 * a7;
  a38 = a38 - a15;
  res[0][3] = a38;
}
static void two_arm_bar_FR_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82, a83, a84, a85, a86, a87, a88, a89, a90, a91, a92, a93, a94, a95;
  cdv a96, a97, a98, a99, a100, a101, a102, a103, a104, a105, a106, a107, a108, a109, a110, a111;
  cdv a112, a113, a114, a115, a116, a117, a118, a119, a120, a121, a122;
  a0 = arg[0][3];
  res[0][0] = a0;
  a1 = arg[0][4];
  res[0][1] = a1;
  a2 = arg[4][23];
  a3 = arg[4][24];
  a4 = arg[0][0];
  a5 = arg[0][2];
  a6 = cd_vcos(a5);
  a7 = arg[4][33];
  a8 = a6 * a7;
  a9 = cd_vsin(a5);
  a10 = arg[4][34];
  a11 = a9 * a10;
  a8 = a8 - a11;
  a11 = a4 + a8;
  a12 = arg[4][21];
  a13 = a11 - a12;
  a14 = a13 * a13;
  a15 = arg[0][1];
  a7 = a9 * a7;
  a10 = a6 * a10;
  a7 = a7 + a10;
  a10 = a15 + a7;
  a16 = arg[4][22];
  a17 = a10 - a16;
  a18 = a17 * a17;
  a14 = a14 + a18;
  a18 = a2 * a2;
  a19 = a14 - a18;
  a20 = a3 * a3;
  a19 = a19 - a20;
  a20 = cd_splat(2.0) * a2;
  a20 = a20 * a3;
  a19 = a19 / a20;
  a20 = a3 * a19;
  a20 = a2 + a20;
  a21 = a20 * a17;
  a22 = arg[4][37];
  a23 = cd_splat(1.0);
  a24 = a19 * a19;
  a23 = a23 - a24;
  a23 = cd_vsqrt(a23);
  a22 = a22 * a23;
  a23 = a3 * a22;
  a24 = a23 * a13;
  a21 = a21 - a24;
  a21 = a21 / a14;
  a20 = a20 * a13;
  a23 = a23 * a17;
  a20 = a20 + a23;
  a20 = a20 / a14;
  a14 = cd_vatan2(a21, a20);
  a23 = cd_splat(6.283185307179586);
  a24 = arg[1][2];
  a24 = a14 - a24;
  a25 = cd_splat(3.141592653589793);
  a24 = a24 + a25;
  a24 = a24 / a23;
  a24 = cd_vfloor(a24);
  a24 = a23 * a24;
  a14 = a14 - a24;
  res[0][2] = a14;
  a22 = cd_vatan2(a22, a19);
  a19 = arg[1][3];
  a19 = a22 - a19;
  a19 = a19 + a25;
  a19 = a19 / a23;
  a19 = cd_vfloor(a19);
  a23 = a23 * a19;
  a22 = a22 - a23;
  res[0][3] = a22;
  res[0][4] = a4;
  res[0][5] = a15;
  res[0][6] = a5;
  a5 = arg[0][8];
  res[0][7] = a5;
  a23 = arg[0][9];
  res[0][8] = a23;
  a19 = a2 * a20;
  a19 = a13 - a19;
  a25 = a2 * a21;
  a24 = a17 - a25;
  a26 = a24 * a13;
  a27 = a17 * a19;
  a26 = a26 - a27;
  a27 = a19 / a26;
  a28 = arg[0][5];
  a29 = arg[0][7];
  a30 = a29 * a7;
  a30 = a28 - a30;
  a31 = a27 * a30;
  a32 = a24 / a26;
  a33 = arg[0][6];
  a34 = a29 * a8;
  a34 = a33 + a34;
  a35 = a32 * a34;
  a31 = a31 + a35;
  res[0][9] = a31;
  a13 = a13 / a26;
  a30 = a13 * a30;
  a17 = a17 / a26;
  a34 = a17 * a34;
  a30 = a30 + a34;
  a34 = -a30;
  res[0][10] = a34;
  res[0][11] = a28;
  res[0][12] = a33;
  res[0][13] = a29;
  a34 = arg[4][14];
  a26 = arg[4][0];
  a35 = cd_vcos(a0);
  a36 = arg[4][2];
  a37 = a35 * a36;
  a1 = a0 + a1;
  a38 = cd_vcos(a1);
  a39 = arg[4][3];
  a40 = a38 * a39;
  a41 = a37 + a40;
  a42 = a26 + a41;
  a43 = arg[4][12];
  a44 = a6 * a43;
  a45 = arg[4][13];
  a46 = a9 * a45;
  a44 = a44 - a46;
  a46 = a4 + a44;
  a46 = a42 - a46;
  a47 = a34 * a46;
  a48 = arg[4][15];
  a0 = cd_vsin(a0);
  a49 = a36 * a0;
  a1 = cd_vsin(a1);
  a39 = a39 * a1;
  a50 = a49 + a39;
  a51 = a50 * a5;
  a39 = a39 * a23;
  a51 = a51 + a39;
  a43 = a9 * a43;
  a45 = a6 * a45;
  a43 = a43 + a45;
  a45 = a29 * a43;
  a45 = a28 - a45;
  a51 = a51 + a45;
  a51 = a48 * a51;
  a47 = a47 - a51;
  res[0][14] = a47;
  a51 = arg[4][1];
  a50 = a51 + a50;
  a45 = a15 + a43;
  a45 = a50 - a45;
  a39 = a34 * a45;
  a41 = a41 * a5;
  a40 = a40 * a23;
  a41 = a41 + a40;
  a40 = a29 * a44;
  a40 = a33 + a40;
  a41 = a41 - a40;
  a48 = a48 * a41;
  a39 = a39 + a48;
  res[0][15] = a39;
  a48 = arg[2][2];
  a41 = arg[4][30];
  a40 = a20 * a41;
  a52 = arg[4][44];
  a53 = a40 * a52;
  a54 = arg[4][25];
  a53 = a53 * a54;
  a55 = arg[4][29];
  a56 = arg[4][45];
  a57 = a56 * a54;
  a58 = a55 * a57;
  a59 = a20 * a58;
  a53 = a53 - a59;
  a59 = a19 / a3;
  a60 = cd_splat(2.0) * a59;
  a61 = arg[4][31];
  a60 = a60 * a61;
  a60 = a60 * a2;
  a62 = arg[4][26];
  a60 = a60 * a62;
  a60 = a60 * a21;
  a60 = a60 * a31;
  a60 = a60 * a30;
  a53 = a53 - a60;
  a60 = a59 * a61;
  a60 = a60 * a2;
  a60 = a60 * a62;
  a60 = a60 * a21;
  a63 = a30 * a30;
  a60 = a60 * a63;
  a53 = a53 + a60;
  a60 = arg[4][32];
  a64 = a59 * a60;
  a65 = a64 * a52;
  a65 = a65 * a62;
  a53 = a53 + a65;
  a65 = a55 * a52;
  a65 = a65 * a54;
  a65 = a65 * a21;
  a53 = a53 + a65;
  a65 = a41 * a56;
  a65 = a65 * a54;
  a65 = a65 * a21;
  a53 = a53 + a65;
  a65 = a61 * a52;
  a65 = a65 * a62;
  a66 = a24 / a3;
  a65 = a65 * a66;
  a53 = a53 + a65;
  a65 = a60 * a56;
  a65 = a65 * a62;
  a65 = a65 * a66;
  a53 = a53 + a65;
  a65 = a52 * a2;
  a65 = a65 * a62;
  a65 = a65 * a21;
  a53 = a53 + a65;
  a65 = a20 * a2;
  a67 = a56 * a62;
  a68 = a65 * a67;
  a53 = a53 - a68;
  a68 = a31 * a30;
  a69 = -a68;
  a69 = cd_splat(2.0) * a69;
  a70 = a62 * a66;
  a71 = a60 * a70;
  a72 = a69 * a71;
  a72 = a72 * a25;
  a53 = a53 - a72;
  a72 = a71 * a25;
  a72 = a72 * a63;
  a53 = a53 - a72;
  a72 = a59 * a62;
  a73 = a60 * a72;
  a74 = a65 * a63;
  a75 = a73 * a74;
  a53 = a53 - a75;
  a75 = a65 * a69;
  a76 = a73 * a75;
  a53 = a53 - a76;
  a70 = a61 * a70;
  a74 = a70 * a74;
  a53 = a53 - a74;
  a75 = a70 * a75;
  a53 = a53 - a75;
  a75 = a61 * a67;
  a74 = a59 * a75;
  a53 = a53 - a74;
  a76 = arg[4][38];
  a76 = a76 * a31;
  a53 = a53 + a76;
  a48 = a48 - a53;
  a53 = arg[4][27];
  a76 = a55 * a55;
  a77 = a20 * a20;
  a78 = a54 * a77;
  a79 = a76 * a78;
  a80 = a53 + a79;
  a81 = a41 * a41;
  a78 = a78 * a81;
  a80 = a80 + a78;
  a82 = a21 * a21;
  a83 = a54 * a82;
  a76 = a76 * a83;
  a80 = a80 + a76;
  a81 = a81 * a83;
  a80 = a80 + a81;
  a18 = a18 * a62;
  a77 = a77 * a18;
  a80 = a80 + a77;
  a82 = a82 * a18;
  a80 = a80 + a82;
  a18 = a65 * a71;
  a83 = cd_splat(2.0) * a18;
  a80 = a80 - a83;
  a72 = a61 * a72;
  a83 = a65 * a72;
  a84 = cd_splat(2.0) * a83;
  a80 = a80 + a84;
  a84 = a25 * a73;
  a85 = cd_splat(2.0) * a84;
  a80 = a80 + a85;
  a85 = a25 * a70;
  a86 = cd_splat(2.0) * a85;
  a80 = a80 + a86;
  a86 = arg[4][28];
  a87 = a61 * a61;
  a88 = a59 * a59;
  a88 = a88 * a62;
  a89 = a87 * a88;
  a90 = a86 + a89;
  a91 = a60 * a60;
  a88 = a88 * a91;
  a90 = a90 + a88;
  a92 = a66 * a66;
  a92 = a62 * a92;
  a87 = a87 * a92;
  a90 = a90 + a87;
  a91 = a91 * a92;
  a90 = a90 + a91;
  a80 = a80 + a90;
  a92 = arg[4][40];
  a80 = a80 + a92;
  a93 = arg[3][0];
  a94 = cd_splat(0.0);
  a95 = arg[5][0];
  a96 = arg[5][4];
  a97 = a6 * a96;
  a98 = arg[5][5];
  a99 = a9 * a98;
  a97 = a97 - a99;
  a99 = a4 + a97;
  a100 = arg[5][2];
  a100 = a99 - a100;
  a100 = a95 * a100;
  a101 = arg[5][1];
  a9 = a9 * a96;
  a6 = a6 * a98;
  a9 = a9 + a6;
  a6 = a15 + a9;
  a98 = arg[5][3];
  a98 = a6 - a98;
  a98 = a101 * a98;
  a100 = a100 + a98;
  a98 = -a100;
  a96 = cd_b2d(a94 < a98);
  a102 = arg[5][6];
  a102 = a102 * a100;
  a100 = arg[5][7];
  a103 = a29 * a9;
  a103 = a28 - a103;
  a103 = a95 * a103;
  a104 = a29 * a97;
  a104 = a33 + a104;
  a104 = a101 * a104;
  a103 = a103 + a104;
  a100 = a100 * a103;
  a102 = a102 + a100;
  a102 = -a102;
  a102 = cd_vfmax(a94, a102);
  a95 = a102 * a95;
  a100 = cd_vif0(a96, a95);
  a93 = a93 + a100;
  a103 = arg[4][42];
  a104 = a103 * a52;
  a93 = a93 + a104;
  a93 = a93 + a47;
  a104 = a27 * a48;
  a105 = arg[2][3];
  a106 = a52 * a62;
  a64 = a64 * a106;
  a61 = a61 * a106;
  a107 = a66 * a61;
  a64 = a64 + a107;
  a107 = a60 * a67;
  a108 = a66 * a107;
  a64 = a64 + a108;
  a31 = a31 * a31;
  a108 = a25 * a31;
  a109 = a108 * a71;
  a64 = a64 + a109;
  a109 = a108 * a72;
  a64 = a64 - a109;
  a109 = a65 * a31;
  a110 = a73 * a109;
  a64 = a64 + a110;
  a110 = a70 * a109;
  a64 = a64 + a110;
  a64 = a64 - a74;
  a74 = arg[4][39];
  a74 = a74 * a30;
  a64 = a64 - a74;
  a105 = a105 - a64;
  a64 = a13 * a105;
  a104 = a104 - a64;
  a64 = a27 * a80;
  a74 = a83 - a18;
  a74 = a74 + a84;
  a74 = a74 + a85;
  a74 = a74 + a90;
  a30 = a13 * a74;
  a64 = a64 - a30;
  a30 = a64 * a27;
  a110 = a27 * a74;
  a111 = arg[4][41];
  a90 = a90 + a111;
  a112 = a13 * a90;
  a110 = a110 - a112;
  a112 = a110 * a13;
  a30 = a30 - a112;
  a112 = a19 * a69;
  a113 = a19 * a31;
  a112 = a112 + a113;
  a19 = a19 * a63;
  a112 = a112 + a19;
  a112 = a112 + a109;
  a29 = a29 * a29;
  a19 = a29 * a8;
  a113 = a112 - a19;
  a114 = a30 * a113;
  a64 = a64 * a32;
  a110 = a110 * a17;
  a64 = a64 - a110;
  a69 = a69 * a24;
  a69 = a69 + a108;
  a110 = a24 * a31;
  a69 = a69 + a110;
  a24 = a24 * a63;
  a69 = a69 + a24;
  a24 = a29 * a7;
  a110 = a69 - a24;
  a115 = a64 * a110;
  a114 = a114 + a115;
  a104 = a104 - a114;
  a93 = a93 + a104;
  a114 = a103 + a30;
  a115 = a93 / a114;
  a116 = a32 * a80;
  a117 = a17 * a74;
  a116 = a116 - a117;
  a117 = a116 * a27;
  a118 = a32 * a74;
  a119 = a17 * a90;
  a118 = a118 - a119;
  a119 = a118 * a13;
  a117 = a117 - a119;
  a119 = a117 / a114;
  a120 = arg[3][1];
  a102 = a102 * a101;
  a101 = cd_vif0(a96, a102);
  a120 = a120 + a101;
  a121 = a103 * a56;
  a120 = a120 + a121;
  a120 = a120 + a39;
  a121 = a32 * a48;
  a122 = a17 * a105;
  a121 = a121 - a122;
  a113 = a117 * a113;
  a116 = a116 * a32;
  a118 = a118 * a17;
  a116 = a116 - a118;
  a110 = a116 * a110;
  a113 = a113 + a110;
  a121 = a121 - a113;
  a120 = a120 + a121;
  a113 = a119 * a93;
  a120 = a120 - a113;
  a113 = a103 + a116;
  a110 = a119 * a119;
  a110 = a110 * a114;
  a113 = a113 - a110;
  a110 = a120 / a113;
  a116 = a8 * a116;
  a64 = a7 * a64;
  a116 = a116 - a64;
  a117 = a8 * a117;
  a30 = a7 * a30;
  a117 = a117 - a30;
  a30 = a117 / a114;
  a64 = a30 * a119;
  a64 = a64 * a114;
  a64 = a116 - a64;
  a64 = a64 / a113;
  a118 = arg[3][2];
  a97 = a97 * a102;
  a97 = cd_vif0(a96, a97);
  a9 = a9 * a95;
  a96 = cd_vif0(a96, a9);
  a97 = a97 - a96;
  a118 = a118 + a97;
  a97 = a44 * a39;
  a96 = a43 * a47;
  a97 = a97 - a96;
  a118 = a118 + a97;
  a121 = a8 * a121;
  a104 = a7 * a104;
  a121 = a121 - a104;
  a118 = a118 + a121;
  a93 = a30 * a93;
  a120 = a64 * a120;
  a93 = a93 + a120;
  a118 = a118 - a93;
  a93 = arg[4][43];
  a116 = a116 * a8;
  a117 = a117 * a7;
  a116 = a116 - a117;
  a116 = a93 + a116;
  a117 = a30 * a30;
  a117 = a117 * a114;
  a114 = a64 * a64;
  a114 = a114 * a113;
  a117 = a117 + a114;
  a116 = a116 - a117;
  a118 = a118 / a116;
  a64 = a64 * a118;
  a110 = a110 - a64;
  a119 = a119 * a110;
  a30 = a30 * a118;
  a119 = a119 + a30;
  a115 = a115 - a119;
  a119 = a7 * a118;
  a115 = a115 - a119;
  a115 = a115 - a19;
  a115 = a115 + a112;
  a112 = a27 * a115;
  a118 = a8 * a118;
  a110 = a110 + a118;
  a110 = a110 - a24;
  a110 = a110 + a69;
  a69 = a32 * a110;
  a112 = a112 + a69;
  a80 = a80 * a112;
  a115 = a13 * a115;
  a110 = a17 * a110;
  a115 = a115 + a110;
  a110 = a74 * a115;
  a80 = a80 - a110;
  a48 = a48 - a80;
  a27 = a27 * a48;
  a74 = a74 * a112;
  a90 = a90 * a115;
  a74 = a74 - a90;
  a105 = a105 - a74;
  a13 = a13 * a105;
  a27 = a27 - a13;
  res[0][16] = a27;
  a32 = a32 * a48;
  a17 = a17 * a105;
  a32 = a32 - a17;
  res[0][17] = a32;
  a8 = a8 - a44;
  a44 = a8 * a8;
  a7 = a7 - a43;
  a43 = a7 * a7;
  a44 = a44 + a43;
  a44 = cd_vsqrt(a44);
  a8 = a8 / a44;
  a43 = a8 * a8;
  a7 = a7 / a44;
  a44 = a7 * a7;
  a17 = a43 + a44;
  a17 = a17 + a43;
  a17 = a17 + a44;
  a8 = a8 / a17;
  a27 = a8 * a27;
  a8 = a8 * a47;
  a7 = a7 / a17;
  a39 = a7 * a39;
  a8 = a8 + a39;
  a27 = a27 - a8;
  a7 = a7 * a32;
  a27 = a27 + a7;
  res[0][18] = a27;
  a27 = cd_splat(0.5);
  a7 = a27 * a103;
  a28 = a28 * a28;
  a33 = a33 * a33;
  a28 = a28 + a33;
  a7 = a7 * a28;
  a93 = a27 * a93;
  a93 = a93 * a29;
  a7 = a7 + a93;
  a4 = a52 * a4;
  a15 = a56 * a15;
  a4 = a4 + a15;
  a103 = a103 * a4;
  a7 = a7 - a103;
  a103 = arg[4][6];
  a4 = a5 * a5;
  a15 = a27 * a4;
  a103 = a103 * a15;
  a93 = arg[4][7];
  a29 = a93 * a15;
  a103 = a103 + a29;
  a29 = a23 * a23;
  a28 = a27 * a29;
  a33 = a93 * a28;
  a103 = a103 + a33;
  a5 = a5 * a23;
  a93 = a93 * a5;
  a103 = a103 + a93;
  a93 = a49 * a4;
  a23 = arg[4][11];
  a33 = arg[4][5];
  a32 = a38 * a33;
  a8 = a23 * a32;
  a39 = a93 * a8;
  a103 = a103 + a39;
  a39 = arg[4][10];
  a17 = a33 * a1;
  a47 = a39 * a17;
  a93 = a93 * a47;
  a103 = a103 + a93;
  a93 = arg[4][8];
  a44 = a93 * a93;
  a43 = arg[4][4];
  a105 = a35 * a35;
  a48 = a43 * a105;
  a13 = a44 * a48;
  a13 = a13 * a15;
  a103 = a103 + a13;
  a13 = arg[4][9];
  a74 = a13 * a13;
  a48 = a48 * a74;
  a48 = a48 * a15;
  a103 = a103 + a48;
  a48 = a0 * a0;
  a90 = a43 * a48;
  a44 = a44 * a90;
  a44 = a44 * a15;
  a103 = a103 + a44;
  a74 = a74 * a90;
  a74 = a74 * a15;
  a103 = a103 + a74;
  a36 = a36 * a36;
  a36 = a36 * a33;
  a105 = a105 * a36;
  a105 = a105 * a15;
  a103 = a103 + a105;
  a48 = a48 * a36;
  a48 = a48 * a15;
  a103 = a103 + a48;
  a17 = a23 * a17;
  a48 = a37 * a4;
  a36 = a17 * a48;
  a103 = a103 - a36;
  a17 = a37 * a17;
  a17 = a17 * a5;
  a103 = a103 - a17;
  a32 = a39 * a32;
  a48 = a32 * a48;
  a103 = a103 + a48;
  a32 = a37 * a32;
  a32 = a32 * a5;
  a103 = a103 + a32;
  a8 = a49 * a8;
  a8 = a8 * a5;
  a103 = a103 + a8;
  a47 = a49 * a47;
  a47 = a47 * a5;
  a103 = a103 + a47;
  a47 = a39 * a39;
  a8 = a38 * a38;
  a8 = a8 * a33;
  a32 = a47 * a8;
  a48 = a32 * a15;
  a103 = a103 + a48;
  a48 = a32 * a28;
  a103 = a103 + a48;
  a32 = a32 * a5;
  a103 = a103 + a32;
  a32 = a23 * a23;
  a8 = a8 * a32;
  a48 = a8 * a15;
  a103 = a103 + a48;
  a48 = a8 * a28;
  a103 = a103 + a48;
  a8 = a8 * a5;
  a103 = a103 + a8;
  a8 = a1 * a1;
  a8 = a33 * a8;
  a47 = a47 * a8;
  a48 = a47 * a15;
  a103 = a103 + a48;
  a48 = a47 * a28;
  a103 = a103 + a48;
  a47 = a47 * a5;
  a103 = a103 + a47;
  a32 = a32 * a8;
  a15 = a32 * a15;
  a103 = a103 + a15;
  a28 = a32 * a28;
  a103 = a103 + a28;
  a32 = a32 * a5;
  a103 = a103 + a32;
  a32 = arg[4][19];
  a32 = a32 * a4;
  a4 = arg[4][20];
  a4 = a4 * a29;
  a32 = a32 + a4;
  a32 = a27 * a32;
  a103 = a103 + a32;
  a7 = a7 + a103;
  a103 = a13 * a52;
  a103 = a103 * a43;
  a103 = a103 * a0;
  a32 = a35 * a93;
  a32 = a32 * a52;
  a32 = a32 * a43;
  a35 = a35 * a13;
  a13 = a56 * a43;
  a35 = a35 * a13;
  a32 = a32 + a35;
  a35 = a52 * a33;
  a4 = a39 * a35;
  a4 = a38 * a4;
  a32 = a32 + a4;
  a4 = a56 * a33;
  a29 = a23 * a4;
  a38 = a38 * a29;
  a32 = a32 + a38;
  a103 = a103 - a32;
  a23 = a23 * a52;
  a23 = a23 * a33;
  a23 = a23 * a1;
  a103 = a103 + a23;
  a26 = a26 * a52;
  a23 = a43 * a26;
  a103 = a103 - a23;
  a51 = a51 * a56;
  a43 = a43 * a51;
  a103 = a103 - a43;
  a26 = a33 * a26;
  a103 = a103 - a26;
  a33 = a33 * a51;
  a103 = a103 - a33;
  a93 = a93 * a13;
  a0 = a0 * a93;
  a103 = a103 - a0;
  a39 = a39 * a4;
  a1 = a1 * a39;
  a103 = a103 - a1;
  a37 = a37 * a35;
  a103 = a103 - a37;
  a49 = a49 * a4;
  a103 = a103 - a49;
  a7 = a7 + a103;
  a34 = a27 * a34;
  a46 = a46 * a46;
  a45 = a45 * a45;
  a46 = a46 + a45;
  a34 = a34 * a46;
  a7 = a7 + a34;
  a34 = a27 * a31;
  a53 = a53 * a34;
  a46 = a86 * a34;
  a53 = a53 + a46;
  a46 = a27 * a63;
  a45 = a86 * a46;
  a53 = a53 + a45;
  a86 = a86 * a68;
  a53 = a53 - a86;
  a73 = a108 * a73;
  a53 = a53 + a73;
  a108 = a108 * a70;
  a53 = a53 + a108;
  a79 = a79 * a34;
  a53 = a53 + a79;
  a78 = a78 * a34;
  a53 = a53 + a78;
  a76 = a76 * a34;
  a53 = a53 + a76;
  a81 = a81 * a34;
  a53 = a53 + a81;
  a77 = a77 * a34;
  a53 = a53 + a77;
  a82 = a82 * a34;
  a53 = a53 + a82;
  a71 = a71 * a109;
  a53 = a53 - a71;
  a18 = a18 * a68;
  a53 = a53 + a18;
  a72 = a72 * a109;
  a53 = a53 + a72;
  a83 = a83 * a68;
  a53 = a53 - a83;
  a84 = a84 * a68;
  a53 = a53 - a84;
  a85 = a85 * a68;
  a53 = a53 - a85;
  a85 = a89 * a34;
  a53 = a53 + a85;
  a85 = a89 * a46;
  a53 = a53 + a85;
  a89 = a89 * a68;
  a53 = a53 - a89;
  a89 = a88 * a34;
  a53 = a53 + a89;
  a89 = a88 * a46;
  a53 = a53 + a89;
  a88 = a88 * a68;
  a53 = a53 - a88;
  a88 = a87 * a34;
  a53 = a53 + a88;
  a88 = a87 * a46;
  a53 = a53 + a88;
  a87 = a87 * a68;
  a53 = a53 - a87;
  a34 = a91 * a34;
  a53 = a53 + a34;
  a46 = a91 * a46;
  a53 = a53 + a46;
  a91 = a91 * a68;
  a53 = a53 - a91;
  a92 = a92 * a31;
  a111 = a111 * a63;
  a92 = a92 + a111;
  a27 = a27 * a92;
  a53 = a53 + a27;
  a7 = a7 + a53;
  a41 = a41 * a52;
  a41 = a41 * a54;
  a41 = a41 * a21;
  a20 = a20 * a55;
  a20 = a20 * a52;
  a20 = a20 * a54;
  a40 = a40 * a57;
  a20 = a20 + a40;
  a61 = a59 * a61;
  a20 = a20 + a61;
  a59 = a59 * a107;
  a20 = a20 + a59;
  a41 = a41 - a20;
  a60 = a60 * a52;
  a60 = a60 * a62;
  a60 = a60 * a66;
  a41 = a41 + a60;
  a52 = a12 * a52;
  a60 = a54 * a52;
  a41 = a41 - a60;
  a56 = a16 * a56;
  a54 = a54 * a56;
  a41 = a41 - a54;
  a52 = a62 * a52;
  a41 = a41 - a52;
  a62 = a62 * a56;
  a41 = a41 - a62;
  a21 = a21 * a58;
  a41 = a41 - a21;
  a66 = a66 * a75;
  a41 = a41 - a66;
  a65 = a65 * a106;
  a41 = a41 - a65;
  a25 = a25 * a67;
  a41 = a41 - a25;
  a7 = a7 + a41;
  res[0][19] = a7;
  a7 = cd_vcos(a14);
  a7 = a2 * a7;
  a12 = a12 + a7;
  a22 = a14 + a22;
  a7 = cd_vcos(a22);
  a7 = a3 * a7;
  a12 = a12 + a7;
  a12 = a12 - a11;
  a12 = a12 * a12;
  a14 = cd_vsin(a14);
  a2 = a2 * a14;
  a16 = a16 + a2;
  a22 = cd_vsin(a22);
  a3 = a3 * a22;
  a16 = a16 + a3;
  a16 = a16 - a10;
  a16 = a16 * a16;
  a12 = a12 + a16;
  a12 = cd_vsqrt(a12);
  a94 = cd_vfmax(a94, a12);
  res[0][20] = a94;
  res[0][21] = a42;
  res[0][22] = a50;
  res[0][23] = a11;
  res[0][24] = a10;
  res[0][25] = a100;
  res[0][26] = a101;
  res[0][27] = a99;
  res[0][28] = a6;
  res[0][29] = a98;
}
/* Lane kernels of two_arm_bar_control_batch.c (linked into the same library). */
void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_FR, scalar and batch (template derive/templates/run_common.c).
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
#define two_arm_bar_FR_NA 2
#define two_arm_bar_FR_NQ 7
#define two_arm_bar_FR_NZ 5
#define two_arm_bar_FR_NY (2 * 5)
#define two_arm_bar_FR_NL 1
#define two_arm_bar_FR_NP 46

/* Record offsets (two_arm_bar_FR_R_<signal>) and metric indices (two_arm_bar_FR_M_<metric>), generated from the
 * one declaration in coopdyn.signals. */
#define two_arm_bar_FR_R_q 0
#define two_arm_bar_FR_R_qd 7
#define two_arm_bar_FR_R_f_grasp 14
#define two_arm_bar_FR_R_internal 18
#define two_arm_bar_FR_R_energy 19
#define two_arm_bar_FR_R_constraint_residual 20
#define two_arm_bar_FR_R_ee_pos 21
#define two_arm_bar_FR_R_f_contact 25
#define two_arm_bar_FR_R_contact_point 27
#define two_arm_bar_FR_R_penetration 29
#define two_arm_bar_FR_R_pose_des 30
#define two_arm_bar_FR_R_vel_des 33
#define two_arm_bar_FR_R_acc_des 36
#define two_arm_bar_FR_R_ee_pos_des 39
#define two_arm_bar_FR_R_internal_des 43
#define two_arm_bar_FR_R_tau_cmd 44
#define two_arm_bar_FR_R_tau 48
#define two_arm_bar_FR_R_saturated 52
#define two_arm_bar_FR_R_END 56
#define two_arm_bar_FR_M_pos_err_max 0
#define two_arm_bar_FR_M_pos_err_rms 1
#define two_arm_bar_FR_M_phi_err_max 2
#define two_arm_bar_FR_M_y_err_steady 3
#define two_arm_bar_FR_M_phi_err_steady 4
#define two_arm_bar_FR_M_ee_err_max 5
#define two_arm_bar_FR_M_ee_err_rms 6
#define two_arm_bar_FR_M_contact_force_peak 7
#define two_arm_bar_FR_M_contact_force_steady 8
#define two_arm_bar_FR_M_contact_start 9
#define two_arm_bar_FR_M_internal_err_max 10
#define two_arm_bar_FR_M_internal_err_rms 11
#define two_arm_bar_FR_M_internal_err_peak_time 12
#define two_arm_bar_FR_M_internal_err_max_post_impact 13
#define two_arm_bar_FR_M_err_max_inflection 14
#define two_arm_bar_FR_M_grasp_force_peak 15
#define two_arm_bar_FR_M_torque_peak 16
#define two_arm_bar_FR_M_saturation_time_max 17
#define two_arm_bar_FR_M_constraint_residual_max 18
#define two_arm_bar_FR_M_vel_err_steady_max 19
#define two_arm_bar_FR_M_omega_err_steady_max 20
#define two_arm_bar_FR_M_energy_max 21
#define two_arm_bar_FR_M_energy_final 22
#define two_arm_bar_FR_M_phi_err_rms 23
#define two_arm_bar_FR_M_pose_err_sq 24
#define two_arm_bar_FR_M_ee_err_sq 25
#define two_arm_bar_FR_M_internal_err_sq 26
#define two_arm_bar_FR_M_torque_sq 27
#define two_arm_bar_FR_M_contact_force_sq 28
#define two_arm_bar_FR_M_END 29

static const int two_arm_bar_FR_rigid[2] = {0, 1};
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

static const int two_arm_bar_FR_arm_of[4] = {0, 0, 1, 1};     /* arm of each joint */
static const int two_arm_bar_FR_wrench_of[2] = {0, 2};  /* offset of each arm's grasp wrench */

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long two_arm_bar_FR_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 2; ++i) {
    if (two_arm_bar_FR_rigid[i]) {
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
static long long two_arm_bar_FR_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 2; ++i)
    if (two_arm_bar_FR_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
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
} two_arm_bar_FR_acc;

static void two_arm_bar_FR_acc_init(two_arm_bar_FR_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void two_arm_bar_FR_acc_row(two_arm_bar_FR_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 2, NQ = 7, NL = 1, NJ = 4, NF = 4, NC = 1 };  /* NC contact pairs */
  const casadi_real *mq = row0 + two_arm_bar_FR_R_q, *mqd = row0 + two_arm_bar_FR_R_qd, *mf = row0 + two_arm_bar_FR_R_f_grasp;
  const casadi_real *mt = row0 + two_arm_bar_FR_R_internal, *mres = row0 + two_arm_bar_FR_R_constraint_residual;
  const casadi_real *mee = row0 + two_arm_bar_FR_R_ee_pos, *mfc = row0 + two_arm_bar_FR_R_f_contact, *mpen = row0 + two_arm_bar_FR_R_penetration;
  const casadi_real *pose_des = row0 + two_arm_bar_FR_R_pose_des, *vel_des = row0 + two_arm_bar_FR_R_vel_des;
  const casadi_real *ee_des = row0 + two_arm_bar_FR_R_ee_pos_des, *t_des = row0 + two_arm_bar_FR_R_internal_des;
  const casadi_real *tau = row0 + two_arm_bar_FR_R_tau, energy = row0[two_arm_bar_FR_R_energy];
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
    const casadi_real* fi = mf + two_arm_bar_FR_wrench_of[i];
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
    if (fabs(tau[i]) > a->tau_arm[two_arm_bar_FR_arm_of[i]]) a->tau_arm[two_arm_bar_FR_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_bar_FR_acc_finish(const two_arm_bar_FR_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 1, NJ = 4 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
#define M_(name) metrics[two_arm_bar_FR_M_##name]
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
  for (i = 0; i < NA; ++i) metrics[two_arm_bar_FR_M_END + i] = a->tau_arm[i], metrics[two_arm_bar_FR_M_END + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[two_arm_bar_FR_M_END + NA + two_arm_bar_FR_arm_of[i]]) metrics[two_arm_bar_FR_M_END + NA + two_arm_bar_FR_arm_of[i]] = sat_time[i];
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_FR with a control law (template derive/templates/batch_loop.c):
 * law->f_v is the law's lane kernel (its own library, compiled with the same lane count).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_FR_law_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (NJ), p (NP), lp (law->nlp), sched (NSCH), task_data (ntask, all members
 * of one kind: runtime/tasks.py),
 * wp (NWP), w_ext (3), tau_max (NJ), measure (1), mpar (6); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_FR_law_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (NJ), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * sens: the sensitivities' hooks (cd_sens_v_t, run_common.c), NULL in a plain batch.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_FR_law_batch(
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
    two_arm_bar_FR_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_FR_acc_init(&acc[l]);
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
#define two_arm_bar_FR_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_FR_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_FR_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_FR_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_FR_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_FR_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FR_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_FR_acc_row(&acc[l], rw0, t, mpar + 6 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_FR_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
      if (sens) {  /* the step and its tangents in one */
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv};
        sens->step(sens->ctx, m0, a, y_new);
      } else {
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FR_cstep_v(a, o);
      }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_FR_blame_divergence(s2l, &bad);
          two_arm_bar_FR_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_FR_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of two_arm_bar_FR (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 10 minimal-state values, NR = 4 reference angles,
 * NQ = 7 coordinates, NS = 2 elbow sines, NT = 4 torques, 3 wrench values,
 * NP = 46 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as two_arm_bar_FR_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} two_arm_bar_FR_stepper_t;

CASADI_SYMBOL_EXPORT long long two_arm_bar_FR_stepper_sizes(long long* out)
{
  out[0] = sizeof(two_arm_bar_FR_stepper_t); out[1] = 10; out[2] = 4; out[3] = 7; out[4] = 2;
  out[5] = 4; out[6] = 46; out[7] = 8; out[8] = 31; out[9] = 30;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of two_arm_bar_FR over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what two_arm_bar_FR_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long two_arm_bar_FR_stepper_init_v(two_arm_bar_FR_stepper_t* c)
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
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FR_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = two_arm_bar_FR_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long two_arm_bar_FR_stepper_step_v(two_arm_bar_FR_stepper_t* c, casadi_real* rec, long long advance)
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
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FR_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = two_arm_bar_FR_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FR_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = two_arm_bar_FR_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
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

/* As two_arm_bar_FR_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void two_arm_bar_FR_stepper_observe_v(two_arm_bar_FR_stepper_t* c, casadi_real* rows)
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
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FR_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of a control law for every running member of a two_arm_bar_FR stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_FR_fmeas), the path (two_arm_bar_path) and the law's lane kernel law->f_v. lp (law->nlp),
 * sched (NSCH), task_data (ntask) and q0 (NT) are shared; xs (n, NX) holds the law's states, member-major.
 * Outputs, member-major, written for running members only (status 0): law_tau (n, NT), xs_next
 * (n, NX), t_des (n, NL), ee_des (n, NEE), task (n, 9): the law's desired pose, velocity and
 * acceleration (its published targets, else the task's), as the controlled run records them.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_FR_law_sample_v(two_arm_bar_FR_stepper_t* c, const cd_law_t* law, long long measure, const casadi_real* lp,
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
      two_arm_bar_FR_fmeas_v(a, o);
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

CASADI_SYMBOL_EXPORT int two_arm_bar_FR_batch_lanes(void) { return CD_LANES; }
