/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps FF.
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

static void two_arm_bar_FF_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2;
  a0 = arg[0][3];
  res[0][0] = a0;
  a0 = arg[0][4];
  res[0][1] = a0;
  a1 = arg[0][5];
  res[0][2] = a1;
  a1 = arg[0][6];
  res[0][3] = a1;
  a2 = arg[0][0];
  res[0][4] = a2;
  a2 = arg[0][1];
  res[0][5] = a2;
  a2 = arg[0][2];
  res[0][6] = a2;
  a2 = arg[0][10];
  res[1][0] = a2;
  a2 = arg[0][11];
  res[1][1] = a2;
  a2 = arg[0][12];
  res[1][2] = a2;
  a2 = arg[0][13];
  res[1][3] = a2;
  a2 = arg[0][7];
  res[1][4] = a2;
  a2 = arg[0][8];
  res[1][5] = a2;
  a2 = arg[0][9];
  res[1][6] = a2;
  a0 = cd_vsin(a0);
  res[2][0] = a0;
  a1 = cd_vsin(a1);
  res[2][1] = a1;
}
static void two_arm_bar_FF_cstep_v(const cdv* const* arg, cdv* const* res)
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
  cdv a176, a177, a178, a179, a180, a181, a182, a183, a184, a185, a186, a187, a188, a189;
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][7];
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
  a23 = arg[0][9];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][8];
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
  a51 = arg[0][10];
  a52 = a50 * a51;
  a53 = arg[0][11];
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
  a52 = arg[3][35];
  a55 = arg[3][21];
  a56 = arg[0][5];
  a57 = cd_vcos(a56);
  a58 = arg[3][23];
  a59 = a57 * a58;
  a60 = arg[0][6];
  a61 = a56 + a60;
  a62 = cd_vcos(a61);
  a63 = arg[3][24];
  a64 = a62 * a63;
  a65 = a59 + a64;
  a66 = a55 + a65;
  a67 = arg[3][33];
  a68 = a9 * a67;
  a69 = arg[3][34];
  a70 = a12 * a69;
  a68 = a68 - a70;
  a70 = a0 + a68;
  a66 = a66 - a70;
  a66 = a52 * a66;
  a70 = arg[3][36];
  a71 = cd_vsin(a56);
  a72 = a58 * a71;
  a61 = cd_vsin(a61);
  a73 = a63 * a61;
  a74 = a72 + a73;
  a75 = arg[0][12];
  a76 = a74 * a75;
  a77 = arg[0][13];
  a78 = a73 * a77;
  a76 = a76 + a78;
  a12 = a12 * a67;
  a9 = a9 * a69;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a76 = a76 + a9;
  a76 = a70 * a76;
  a66 = a66 - a76;
  a26 = a26 + a66;
  a26 = a26 / a27;
  a76 = a4 * a26;
  a76 = a3 + a76;
  a9 = cd_splat(2.0) * a76;
  a9 = a3 + a9;
  a78 = a4 * a3;
  a78 = a0 + a78;
  a79 = a4 * a23;
  a79 = a8 + a79;
  a80 = cd_vcos(a79);
  a81 = a80 * a10;
  a79 = cd_vsin(a79);
  a82 = a79 * a13;
  a81 = a81 - a82;
  a82 = a78 + a81;
  a82 = a82 - a15;
  a82 = a7 * a82;
  a83 = a4 * a25;
  a83 = a17 + a83;
  a84 = a79 * a10;
  a85 = a80 * a13;
  a84 = a84 + a85;
  a85 = a83 + a84;
  a85 = a85 - a20;
  a85 = a16 * a85;
  a82 = a82 + a85;
  a85 = -a82;
  a85 = cd_b2d(a6 < a85);
  a82 = a21 * a82;
  a86 = arg[2][2];
  a14 = a14 * a16;
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a18 = cd_vif0(a19, a18);
  a11 = a11 - a18;
  a11 = a86 + a11;
  a18 = arg[3][1];
  a24 = a18 + a50;
  a87 = a17 + a54;
  a24 = a24 - a87;
  a24 = a30 * a24;
  a87 = a41 * a51;
  a88 = a40 * a53;
  a87 = a87 + a88;
  a88 = a23 * a44;
  a88 = a25 + a88;
  a87 = a87 - a88;
  a87 = a46 * a87;
  a24 = a24 + a87;
  a44 = a44 * a24;
  a54 = a54 * a42;
  a44 = a44 - a54;
  a11 = a11 + a44;
  a44 = arg[3][22];
  a54 = a44 + a74;
  a87 = a17 + a12;
  a54 = a54 - a87;
  a54 = a52 * a54;
  a87 = a65 * a75;
  a88 = a64 * a77;
  a87 = a87 + a88;
  a88 = a23 * a68;
  a88 = a25 + a88;
  a87 = a87 - a88;
  a87 = a70 * a87;
  a54 = a54 + a87;
  a68 = a68 * a54;
  a12 = a12 * a66;
  a68 = a68 - a12;
  a11 = a11 + a68;
  a68 = arg[3][43];
  a11 = a11 / a68;
  a12 = a4 * a11;
  a12 = a23 + a12;
  a87 = a12 * a84;
  a87 = a76 - a87;
  a87 = a7 * a87;
  a88 = arg[2][1];
  a19 = cd_vif0(a19, a14);
  a19 = a88 + a19;
  a14 = arg[3][45];
  a89 = a27 * a14;
  a19 = a19 + a89;
  a19 = a19 + a24;
  a19 = a19 + a54;
  a19 = a19 / a27;
  a90 = a4 * a19;
  a90 = a25 + a90;
  a91 = a12 * a81;
  a91 = a90 + a91;
  a91 = a16 * a91;
  a87 = a87 + a91;
  a87 = a22 * a87;
  a82 = a82 + a87;
  a82 = -a82;
  a82 = cd_vfmax(a6, a82);
  a87 = a82 * a7;
  a91 = cd_vif0(a85, a87);
  a91 = a5 + a91;
  a91 = a91 + a29;
  a92 = a4 * a51;
  a92 = a32 + a92;
  a93 = cd_vcos(a92);
  a94 = a93 * a34;
  a95 = a4 * a53;
  a95 = a36 + a95;
  a95 = a92 + a95;
  a96 = cd_vcos(a95);
  a97 = a96 * a39;
  a98 = a94 + a97;
  a99 = a31 + a98;
  a100 = a80 * a43;
  a101 = a79 * a45;
  a100 = a100 - a101;
  a101 = a78 + a100;
  a99 = a99 - a101;
  a99 = a30 * a99;
  a92 = cd_vsin(a92);
  a101 = a34 * a92;
  a95 = cd_vsin(a95);
  a102 = a39 * a95;
  a103 = a101 + a102;
  a104 = arg[3][7];
  a105 = arg[3][10];
  a106 = a105 * a105;
  a107 = a38 * a38;
  a108 = arg[3][5];
  a107 = a107 * a108;
  a109 = a106 * a107;
  a109 = a104 + a109;
  a110 = arg[3][11];
  a111 = a110 * a110;
  a107 = a107 * a111;
  a109 = a109 + a107;
  a107 = a37 * a37;
  a107 = a108 * a107;
  a112 = a106 * a107;
  a109 = a109 + a112;
  a107 = a111 * a107;
  a109 = a109 + a107;
  a107 = arg[3][20];
  a112 = a109 + a107;
  a113 = arg[3][6];
  a114 = arg[3][8];
  a115 = a114 * a114;
  a116 = arg[3][4];
  a117 = a33 * a33;
  a118 = a116 * a117;
  a119 = a115 * a118;
  a119 = a113 + a119;
  a120 = arg[3][9];
  a121 = a120 * a120;
  a118 = a118 * a121;
  a119 = a119 + a118;
  a118 = a47 * a47;
  a122 = a116 * a118;
  a123 = a115 * a122;
  a119 = a119 + a123;
  a122 = a121 * a122;
  a119 = a119 + a122;
  a122 = a34 * a34;
  a122 = a122 * a108;
  a117 = a117 * a122;
  a119 = a119 + a117;
  a118 = a118 * a122;
  a119 = a119 + a118;
  a118 = a108 * a37;
  a117 = a110 * a118;
  a123 = a35 * a117;
  a124 = cd_splat(2.0) * a123;
  a119 = a119 - a124;
  a124 = a38 * a108;
  a125 = a105 * a124;
  a126 = a35 * a125;
  a127 = cd_splat(2.0) * a126;
  a119 = a119 + a127;
  a124 = a110 * a124;
  a127 = a48 * a124;
  a128 = cd_splat(2.0) * a127;
  a119 = a119 + a128;
  a118 = a105 * a118;
  a128 = a48 * a118;
  a129 = cd_splat(2.0) * a128;
  a119 = a119 + a129;
  a119 = a119 + a109;
  a129 = arg[3][19];
  a119 = a119 + a129;
  a130 = a119 * a112;
  a126 = a126 - a123;
  a126 = a126 + a127;
  a126 = a126 + a128;
  a126 = a126 + a109;
  a109 = a126 * a126;
  a130 = a130 - a109;
  a112 = a112 / a130;
  a109 = arg[1][0];
  a128 = a33 * a120;
  a128 = a128 * a28;
  a128 = a128 * a116;
  a127 = a14 * a116;
  a127 = a114 * a127;
  a33 = a33 * a127;
  a128 = a128 - a33;
  a33 = cd_splat(2.0) * a38;
  a33 = a33 * a105;
  a33 = a33 * a34;
  a33 = a33 * a108;
  a33 = a33 * a47;
  a33 = a33 * a51;
  a33 = a33 * a53;
  a128 = a128 + a33;
  a33 = a38 * a105;
  a33 = a33 * a34;
  a33 = a33 * a108;
  a33 = a33 * a47;
  a123 = a53 * a53;
  a33 = a33 * a123;
  a128 = a128 + a33;
  a33 = a38 * a110;
  a131 = a33 * a28;
  a131 = a131 * a108;
  a128 = a128 + a131;
  a114 = a114 * a28;
  a114 = a114 * a116;
  a131 = a114 * a47;
  a128 = a128 + a131;
  a131 = a120 * a14;
  a131 = a131 * a116;
  a132 = a131 * a47;
  a128 = a128 + a132;
  a132 = a105 * a28;
  a132 = a132 * a108;
  a133 = a132 * a37;
  a128 = a128 + a133;
  a133 = a110 * a14;
  a133 = a133 * a108;
  a134 = a133 * a37;
  a128 = a128 + a134;
  a134 = a28 * a34;
  a134 = a134 * a108;
  a47 = a134 * a47;
  a128 = a128 + a47;
  a47 = a14 * a108;
  a135 = a35 * a47;
  a128 = a128 - a135;
  a135 = a51 * a53;
  a135 = cd_splat(2.0) * a135;
  a136 = a135 * a117;
  a136 = a136 * a48;
  a128 = a128 - a136;
  a136 = a117 * a48;
  a136 = a136 * a123;
  a128 = a128 - a136;
  a123 = a35 * a123;
  a136 = a124 * a123;
  a128 = a128 - a136;
  a135 = a35 * a135;
  a136 = a124 * a135;
  a128 = a128 - a136;
  a123 = a118 * a123;
  a128 = a128 - a123;
  a135 = a118 * a135;
  a128 = a128 - a135;
  a135 = a105 * a47;
  a38 = a38 * a135;
  a128 = a128 - a38;
  a123 = arg[3][17];
  a136 = a123 * a51;
  a128 = a128 + a136;
  a128 = a109 - a128;
  a41 = a41 * a24;
  a50 = a50 * a42;
  a41 = a41 - a50;
  a128 = a128 - a41;
  a112 = a112 * a128;
  a126 = a126 / a130;
  a41 = arg[1][1];
  a50 = a28 * a108;
  a33 = a33 * a50;
  a136 = a105 * a50;
  a137 = a37 * a136;
  a33 = a33 + a137;
  a137 = a110 * a47;
  a37 = a37 * a137;
  a33 = a33 + a37;
  a37 = a51 * a51;
  a48 = a48 * a37;
  a117 = a48 * a117;
  a33 = a33 + a117;
  a48 = a48 * a125;
  a33 = a33 - a48;
  a35 = a35 * a37;
  a124 = a124 * a35;
  a33 = a33 + a124;
  a118 = a118 * a35;
  a33 = a33 + a118;
  a33 = a33 - a38;
  a38 = arg[3][18];
  a118 = a38 * a53;
  a33 = a33 + a118;
  a33 = a41 - a33;
  a40 = a40 * a24;
  a49 = a49 * a42;
  a40 = a40 - a49;
  a33 = a33 - a40;
  a40 = a126 * a33;
  a112 = a112 - a40;
  a40 = a4 * a112;
  a40 = a51 + a40;
  a49 = a103 * a40;
  a119 = a119 / a130;
  a119 = a119 * a33;
  a126 = a126 * a128;
  a119 = a119 - a126;
  a126 = a4 * a119;
  a126 = a53 + a126;
  a128 = a102 * a126;
  a49 = a49 + a128;
  a128 = a79 * a43;
  a33 = a80 * a45;
  a128 = a128 + a33;
  a33 = a12 * a128;
  a33 = a76 - a33;
  a49 = a49 + a33;
  a49 = a46 * a49;
  a99 = a99 - a49;
  a91 = a91 + a99;
  a49 = a4 * a75;
  a49 = a56 + a49;
  a33 = cd_vcos(a49);
  a130 = a33 * a58;
  a42 = a4 * a77;
  a42 = a60 + a42;
  a42 = a49 + a42;
  a24 = cd_vcos(a42);
  a118 = a24 * a63;
  a35 = a130 + a118;
  a124 = a55 + a35;
  a37 = a80 * a67;
  a48 = a79 * a69;
  a37 = a37 - a48;
  a78 = a78 + a37;
  a124 = a124 - a78;
  a124 = a52 * a124;
  a49 = cd_vsin(a49);
  a78 = a58 * a49;
  a42 = cd_vsin(a42);
  a48 = a63 * a42;
  a125 = a78 + a48;
  a117 = arg[3][28];
  a138 = arg[3][31];
  a139 = a138 * a138;
  a140 = a62 * a62;
  a141 = arg[3][26];
  a140 = a140 * a141;
  a142 = a139 * a140;
  a142 = a117 + a142;
  a143 = arg[3][32];
  a144 = a143 * a143;
  a140 = a140 * a144;
  a142 = a142 + a140;
  a140 = a61 * a61;
  a140 = a141 * a140;
  a145 = a139 * a140;
  a142 = a142 + a145;
  a140 = a144 * a140;
  a142 = a142 + a140;
  a140 = arg[3][41];
  a145 = a142 + a140;
  a146 = arg[3][27];
  a147 = arg[3][29];
  a148 = a147 * a147;
  a149 = arg[3][25];
  a150 = a57 * a57;
  a151 = a149 * a150;
  a152 = a148 * a151;
  a152 = a146 + a152;
  a153 = arg[3][30];
  a154 = a153 * a153;
  a151 = a151 * a154;
  a152 = a152 + a151;
  a151 = a71 * a71;
  a155 = a149 * a151;
  a156 = a148 * a155;
  a152 = a152 + a156;
  a155 = a154 * a155;
  a152 = a152 + a155;
  a155 = a58 * a58;
  a155 = a155 * a141;
  a150 = a150 * a155;
  a152 = a152 + a150;
  a151 = a151 * a155;
  a152 = a152 + a151;
  a151 = a141 * a61;
  a150 = a143 * a151;
  a156 = a59 * a150;
  a157 = cd_splat(2.0) * a156;
  a152 = a152 - a157;
  a157 = a62 * a141;
  a158 = a138 * a157;
  a159 = a59 * a158;
  a160 = cd_splat(2.0) * a159;
  a152 = a152 + a160;
  a157 = a143 * a157;
  a160 = a72 * a157;
  a161 = cd_splat(2.0) * a160;
  a152 = a152 + a161;
  a151 = a138 * a151;
  a161 = a72 * a151;
  a162 = cd_splat(2.0) * a161;
  a152 = a152 + a162;
  a152 = a152 + a142;
  a162 = arg[3][40];
  a152 = a152 + a162;
  a163 = a152 * a145;
  a159 = a159 - a156;
  a159 = a159 + a160;
  a159 = a159 + a161;
  a159 = a159 + a142;
  a142 = a159 * a159;
  a163 = a163 - a142;
  a145 = a145 / a163;
  a142 = arg[1][2];
  a161 = a57 * a153;
  a161 = a161 * a28;
  a161 = a161 * a149;
  a160 = a14 * a149;
  a160 = a147 * a160;
  a57 = a57 * a160;
  a161 = a161 - a57;
  a57 = cd_splat(2.0) * a62;
  a57 = a57 * a138;
  a57 = a57 * a58;
  a57 = a57 * a141;
  a57 = a57 * a71;
  a57 = a57 * a75;
  a57 = a57 * a77;
  a161 = a161 + a57;
  a57 = a62 * a138;
  a57 = a57 * a58;
  a57 = a57 * a141;
  a57 = a57 * a71;
  a156 = a77 * a77;
  a57 = a57 * a156;
  a161 = a161 + a57;
  a57 = a62 * a143;
  a164 = a57 * a28;
  a164 = a164 * a141;
  a161 = a161 + a164;
  a147 = a147 * a28;
  a147 = a147 * a149;
  a164 = a147 * a71;
  a161 = a161 + a164;
  a164 = a153 * a14;
  a164 = a164 * a149;
  a165 = a164 * a71;
  a161 = a161 + a165;
  a165 = a138 * a28;
  a165 = a165 * a141;
  a166 = a165 * a61;
  a161 = a161 + a166;
  a166 = a143 * a14;
  a166 = a166 * a141;
  a167 = a166 * a61;
  a161 = a161 + a167;
  a167 = a28 * a58;
  a167 = a167 * a141;
  a71 = a167 * a71;
  a161 = a161 + a71;
  a14 = a14 * a141;
  a71 = a59 * a14;
  a161 = a161 - a71;
  a71 = a75 * a77;
  a71 = cd_splat(2.0) * a71;
  a168 = a71 * a150;
  a168 = a168 * a72;
  a161 = a161 - a168;
  a168 = a150 * a72;
  a168 = a168 * a156;
  a161 = a161 - a168;
  a156 = a59 * a156;
  a168 = a157 * a156;
  a161 = a161 - a168;
  a71 = a59 * a71;
  a168 = a157 * a71;
  a161 = a161 - a168;
  a156 = a151 * a156;
  a161 = a161 - a156;
  a71 = a151 * a71;
  a161 = a161 - a71;
  a71 = a138 * a14;
  a62 = a62 * a71;
  a161 = a161 - a62;
  a156 = arg[3][38];
  a168 = a156 * a75;
  a161 = a161 + a168;
  a161 = a142 - a161;
  a65 = a65 * a54;
  a74 = a74 * a66;
  a65 = a65 - a74;
  a161 = a161 - a65;
  a145 = a145 * a161;
  a159 = a159 / a163;
  a65 = arg[1][3];
  a74 = a28 * a141;
  a57 = a57 * a74;
  a168 = a138 * a74;
  a169 = a61 * a168;
  a57 = a57 + a169;
  a169 = a143 * a14;
  a61 = a61 * a169;
  a57 = a57 + a61;
  a61 = a75 * a75;
  a72 = a72 * a61;
  a150 = a72 * a150;
  a57 = a57 + a150;
  a72 = a72 * a158;
  a57 = a57 - a72;
  a59 = a59 * a61;
  a157 = a157 * a59;
  a57 = a57 + a157;
  a151 = a151 * a59;
  a57 = a57 + a151;
  a57 = a57 - a62;
  a62 = arg[3][39];
  a151 = a62 * a77;
  a57 = a57 + a151;
  a57 = a65 - a57;
  a64 = a64 * a54;
  a73 = a73 * a66;
  a64 = a64 - a73;
  a57 = a57 - a64;
  a64 = a159 * a57;
  a145 = a145 - a64;
  a64 = a4 * a145;
  a64 = a75 + a64;
  a73 = a125 * a64;
  a152 = a152 / a163;
  a152 = a152 * a57;
  a159 = a159 * a161;
  a152 = a152 - a159;
  a159 = a4 * a152;
  a159 = a77 + a159;
  a161 = a48 * a159;
  a73 = a73 + a161;
  a79 = a79 * a67;
  a80 = a80 * a69;
  a79 = a79 + a80;
  a80 = a12 * a79;
  a80 = a76 - a80;
  a73 = a73 + a80;
  a73 = a70 * a73;
  a124 = a124 - a73;
  a91 = a91 + a124;
  a91 = a91 / a27;
  a73 = a4 * a91;
  a73 = a3 + a73;
  a80 = cd_splat(2.0) * a73;
  a9 = a9 + a80;
  a76 = a4 * a76;
  a76 = a0 + a76;
  a80 = a4 * a12;
  a80 = a8 + a80;
  a161 = cd_vcos(a80);
  a57 = a161 * a10;
  a80 = cd_vsin(a80);
  a163 = a80 * a13;
  a57 = a57 - a163;
  a163 = a76 + a57;
  a163 = a163 - a15;
  a163 = a7 * a163;
  a66 = a4 * a90;
  a66 = a17 + a66;
  a54 = a80 * a10;
  a151 = a161 * a13;
  a54 = a54 + a151;
  a151 = a66 + a54;
  a151 = a151 - a20;
  a151 = a16 * a151;
  a163 = a163 + a151;
  a151 = -a163;
  a151 = cd_b2d(a6 < a151);
  a163 = a21 * a163;
  a82 = a82 * a16;
  a81 = a81 * a82;
  a81 = cd_vif0(a85, a81);
  a84 = a84 * a87;
  a84 = cd_vif0(a85, a84);
  a81 = a81 - a84;
  a81 = a86 + a81;
  a84 = a18 + a103;
  a87 = a83 + a128;
  a84 = a84 - a87;
  a84 = a30 * a84;
  a87 = a98 * a40;
  a59 = a97 * a126;
  a87 = a87 + a59;
  a59 = a12 * a100;
  a59 = a90 + a59;
  a87 = a87 - a59;
  a87 = a46 * a87;
  a84 = a84 + a87;
  a100 = a100 * a84;
  a128 = a128 * a99;
  a100 = a100 - a128;
  a81 = a81 + a100;
  a100 = a44 + a125;
  a83 = a83 + a79;
  a100 = a100 - a83;
  a100 = a52 * a100;
  a83 = a35 * a64;
  a128 = a118 * a159;
  a83 = a83 + a128;
  a128 = a12 * a37;
  a128 = a90 + a128;
  a83 = a83 - a128;
  a83 = a70 * a83;
  a100 = a100 + a83;
  a37 = a37 * a100;
  a79 = a79 * a124;
  a37 = a37 - a79;
  a81 = a81 + a37;
  a81 = a81 / a68;
  a37 = a4 * a81;
  a37 = a23 + a37;
  a79 = a37 * a54;
  a79 = a73 - a79;
  a79 = a7 * a79;
  a85 = cd_vif0(a85, a82);
  a85 = a88 + a85;
  a85 = a85 + a89;
  a85 = a85 + a84;
  a85 = a85 + a100;
  a85 = a85 / a27;
  a82 = a4 * a85;
  a82 = a25 + a82;
  a83 = a37 * a57;
  a83 = a82 + a83;
  a83 = a16 * a83;
  a79 = a79 + a83;
  a79 = a22 * a79;
  a163 = a163 + a79;
  a163 = -a163;
  a163 = cd_vfmax(a6, a163);
  a79 = a163 * a7;
  a83 = cd_vif0(a151, a79);
  a83 = a5 + a83;
  a83 = a83 + a29;
  a128 = a4 * a40;
  a128 = a32 + a128;
  a87 = cd_vcos(a128);
  a59 = a87 * a34;
  a157 = a4 * a126;
  a157 = a36 + a157;
  a157 = a128 + a157;
  a61 = cd_vcos(a157);
  a72 = a61 * a39;
  a158 = a59 + a72;
  a150 = a31 + a158;
  a170 = a161 * a43;
  a171 = a80 * a45;
  a170 = a170 - a171;
  a171 = a76 + a170;
  a150 = a150 - a171;
  a150 = a30 * a150;
  a128 = cd_vsin(a128);
  a171 = a34 * a128;
  a157 = cd_vsin(a157);
  a172 = a39 * a157;
  a173 = a171 + a172;
  a174 = a96 * a96;
  a174 = a174 * a108;
  a175 = a106 * a174;
  a175 = a104 + a175;
  a174 = a174 * a111;
  a175 = a175 + a174;
  a174 = a95 * a95;
  a174 = a108 * a174;
  a176 = a106 * a174;
  a175 = a175 + a176;
  a174 = a111 * a174;
  a175 = a175 + a174;
  a174 = a175 + a107;
  a176 = a93 * a93;
  a177 = a116 * a176;
  a178 = a115 * a177;
  a178 = a113 + a178;
  a177 = a177 * a121;
  a178 = a178 + a177;
  a177 = a92 * a92;
  a179 = a116 * a177;
  a180 = a115 * a179;
  a178 = a178 + a180;
  a179 = a121 * a179;
  a178 = a178 + a179;
  a176 = a176 * a122;
  a178 = a178 + a176;
  a177 = a177 * a122;
  a178 = a178 + a177;
  a177 = a108 * a95;
  a176 = a110 * a177;
  a179 = a94 * a176;
  a180 = cd_splat(2.0) * a179;
  a178 = a178 - a180;
  a180 = a96 * a108;
  a181 = a105 * a180;
  a182 = a94 * a181;
  a183 = cd_splat(2.0) * a182;
  a178 = a178 + a183;
  a180 = a110 * a180;
  a183 = a101 * a180;
  a184 = cd_splat(2.0) * a183;
  a178 = a178 + a184;
  a177 = a105 * a177;
  a184 = a101 * a177;
  a185 = cd_splat(2.0) * a184;
  a178 = a178 + a185;
  a178 = a178 + a175;
  a178 = a178 + a129;
  a185 = a178 * a174;
  a182 = a182 - a179;
  a182 = a182 + a183;
  a182 = a182 + a184;
  a182 = a182 + a175;
  a175 = a182 * a182;
  a185 = a185 - a175;
  a174 = a174 / a185;
  a175 = a93 * a120;
  a175 = a175 * a28;
  a175 = a175 * a116;
  a93 = a93 * a127;
  a175 = a175 - a93;
  a93 = cd_splat(2.0) * a96;
  a93 = a93 * a105;
  a93 = a93 * a34;
  a93 = a93 * a108;
  a93 = a93 * a92;
  a93 = a93 * a40;
  a93 = a93 * a126;
  a175 = a175 + a93;
  a93 = a96 * a105;
  a93 = a93 * a34;
  a93 = a93 * a108;
  a93 = a93 * a92;
  a184 = a126 * a126;
  a93 = a93 * a184;
  a175 = a175 + a93;
  a93 = a96 * a110;
  a183 = a93 * a28;
  a183 = a183 * a108;
  a175 = a175 + a183;
  a183 = a114 * a92;
  a175 = a175 + a183;
  a183 = a131 * a92;
  a175 = a175 + a183;
  a183 = a132 * a95;
  a175 = a175 + a183;
  a183 = a133 * a95;
  a175 = a175 + a183;
  a92 = a134 * a92;
  a175 = a175 + a92;
  a92 = a94 * a47;
  a175 = a175 - a92;
  a92 = a40 * a126;
  a92 = cd_splat(2.0) * a92;
  a183 = a92 * a176;
  a183 = a183 * a101;
  a175 = a175 - a183;
  a183 = a176 * a101;
  a183 = a183 * a184;
  a175 = a175 - a183;
  a184 = a94 * a184;
  a183 = a180 * a184;
  a175 = a175 - a183;
  a92 = a94 * a92;
  a183 = a180 * a92;
  a175 = a175 - a183;
  a184 = a177 * a184;
  a175 = a175 - a184;
  a92 = a177 * a92;
  a175 = a175 - a92;
  a96 = a96 * a135;
  a175 = a175 - a96;
  a92 = a123 * a40;
  a175 = a175 + a92;
  a175 = a109 - a175;
  a98 = a98 * a84;
  a103 = a103 * a99;
  a98 = a98 - a103;
  a175 = a175 - a98;
  a174 = a174 * a175;
  a182 = a182 / a185;
  a93 = a93 * a50;
  a98 = a95 * a136;
  a93 = a93 + a98;
  a95 = a95 * a137;
  a93 = a93 + a95;
  a95 = a40 * a40;
  a101 = a101 * a95;
  a176 = a101 * a176;
  a93 = a93 + a176;
  a101 = a101 * a181;
  a93 = a93 - a101;
  a94 = a94 * a95;
  a180 = a180 * a94;
  a93 = a93 + a180;
  a177 = a177 * a94;
  a93 = a93 + a177;
  a93 = a93 - a96;
  a96 = a38 * a126;
  a93 = a93 + a96;
  a93 = a41 - a93;
  a97 = a97 * a84;
  a102 = a102 * a99;
  a97 = a97 - a102;
  a93 = a93 - a97;
  a97 = a182 * a93;
  a174 = a174 - a97;
  a97 = a4 * a174;
  a97 = a51 + a97;
  a102 = a173 * a97;
  a178 = a178 / a185;
  a178 = a178 * a93;
  a182 = a182 * a175;
  a178 = a178 - a182;
  a182 = a4 * a178;
  a182 = a53 + a182;
  a175 = a172 * a182;
  a102 = a102 + a175;
  a175 = a80 * a43;
  a93 = a161 * a45;
  a175 = a175 + a93;
  a93 = a37 * a175;
  a93 = a73 - a93;
  a102 = a102 + a93;
  a102 = a46 * a102;
  a150 = a150 - a102;
  a83 = a83 + a150;
  a102 = a4 * a64;
  a102 = a56 + a102;
  a93 = cd_vcos(a102);
  a185 = a93 * a58;
  a99 = a4 * a159;
  a99 = a60 + a99;
  a99 = a102 + a99;
  a84 = cd_vcos(a99);
  a96 = a84 * a63;
  a177 = a185 + a96;
  a94 = a55 + a177;
  a180 = a161 * a67;
  a95 = a80 * a69;
  a180 = a180 - a95;
  a76 = a76 + a180;
  a94 = a94 - a76;
  a94 = a52 * a94;
  a102 = cd_vsin(a102);
  a76 = a58 * a102;
  a99 = cd_vsin(a99);
  a95 = a63 * a99;
  a101 = a76 + a95;
  a181 = a24 * a24;
  a181 = a181 * a141;
  a176 = a139 * a181;
  a176 = a117 + a176;
  a181 = a181 * a144;
  a176 = a176 + a181;
  a181 = a42 * a42;
  a181 = a141 * a181;
  a98 = a139 * a181;
  a176 = a176 + a98;
  a181 = a144 * a181;
  a176 = a176 + a181;
  a181 = a176 + a140;
  a98 = a33 * a33;
  a103 = a149 * a98;
  a92 = a148 * a103;
  a92 = a146 + a92;
  a103 = a103 * a154;
  a92 = a92 + a103;
  a103 = a49 * a49;
  a184 = a149 * a103;
  a183 = a148 * a184;
  a92 = a92 + a183;
  a184 = a154 * a184;
  a92 = a92 + a184;
  a98 = a98 * a155;
  a92 = a92 + a98;
  a103 = a103 * a155;
  a92 = a92 + a103;
  a103 = a141 * a42;
  a98 = a143 * a103;
  a184 = a130 * a98;
  a183 = cd_splat(2.0) * a184;
  a92 = a92 - a183;
  a183 = a24 * a141;
  a179 = a138 * a183;
  a186 = a130 * a179;
  a187 = cd_splat(2.0) * a186;
  a92 = a92 + a187;
  a183 = a143 * a183;
  a187 = a78 * a183;
  a188 = cd_splat(2.0) * a187;
  a92 = a92 + a188;
  a103 = a138 * a103;
  a188 = a78 * a103;
  a189 = cd_splat(2.0) * a188;
  a92 = a92 + a189;
  a92 = a92 + a176;
  a92 = a92 + a162;
  a189 = a92 * a181;
  a186 = a186 - a184;
  a186 = a186 + a187;
  a186 = a186 + a188;
  a186 = a186 + a176;
  a176 = a186 * a186;
  a189 = a189 - a176;
  a181 = a181 / a189;
  a176 = a33 * a153;
  a176 = a176 * a28;
  a176 = a176 * a149;
  a33 = a33 * a160;
  a176 = a176 - a33;
  a33 = cd_splat(2.0) * a24;
  a33 = a33 * a138;
  a33 = a33 * a58;
  a33 = a33 * a141;
  a33 = a33 * a49;
  a33 = a33 * a64;
  a33 = a33 * a159;
  a176 = a176 + a33;
  a33 = a24 * a138;
  a33 = a33 * a58;
  a33 = a33 * a141;
  a33 = a33 * a49;
  a188 = a159 * a159;
  a33 = a33 * a188;
  a176 = a176 + a33;
  a33 = a24 * a143;
  a187 = a33 * a28;
  a187 = a187 * a141;
  a176 = a176 + a187;
  a187 = a147 * a49;
  a176 = a176 + a187;
  a187 = a164 * a49;
  a176 = a176 + a187;
  a187 = a165 * a42;
  a176 = a176 + a187;
  a187 = a166 * a42;
  a176 = a176 + a187;
  a49 = a167 * a49;
  a176 = a176 + a49;
  a49 = a130 * a14;
  a176 = a176 - a49;
  a49 = a64 * a159;
  a49 = cd_splat(2.0) * a49;
  a187 = a49 * a98;
  a187 = a187 * a78;
  a176 = a176 - a187;
  a187 = a98 * a78;
  a187 = a187 * a188;
  a176 = a176 - a187;
  a188 = a130 * a188;
  a187 = a183 * a188;
  a176 = a176 - a187;
  a49 = a130 * a49;
  a187 = a183 * a49;
  a176 = a176 - a187;
  a188 = a103 * a188;
  a176 = a176 - a188;
  a49 = a103 * a49;
  a176 = a176 - a49;
  a24 = a24 * a71;
  a176 = a176 - a24;
  a49 = a156 * a64;
  a176 = a176 + a49;
  a176 = a142 - a176;
  a35 = a35 * a100;
  a125 = a125 * a124;
  a35 = a35 - a125;
  a176 = a176 - a35;
  a181 = a181 * a176;
  a186 = a186 / a189;
  a33 = a33 * a74;
  a35 = a42 * a168;
  a33 = a33 + a35;
  a42 = a42 * a169;
  a33 = a33 + a42;
  a42 = a64 * a64;
  a78 = a78 * a42;
  a98 = a78 * a98;
  a33 = a33 + a98;
  a78 = a78 * a179;
  a33 = a33 - a78;
  a130 = a130 * a42;
  a183 = a183 * a130;
  a33 = a33 + a183;
  a103 = a103 * a130;
  a33 = a33 + a103;
  a33 = a33 - a24;
  a24 = a62 * a159;
  a33 = a33 + a24;
  a33 = a65 - a33;
  a118 = a118 * a100;
  a48 = a48 * a124;
  a118 = a118 - a48;
  a33 = a33 - a118;
  a118 = a186 * a33;
  a181 = a181 - a118;
  a118 = a4 * a181;
  a118 = a75 + a118;
  a48 = a101 * a118;
  a92 = a92 / a189;
  a92 = a92 * a33;
  a186 = a186 * a176;
  a92 = a92 - a186;
  a4 = a4 * a92;
  a4 = a77 + a4;
  a186 = a95 * a4;
  a48 = a48 + a186;
  a80 = a80 * a67;
  a161 = a161 * a69;
  a80 = a80 + a161;
  a161 = a37 * a80;
  a161 = a73 - a161;
  a48 = a48 + a161;
  a48 = a70 * a48;
  a94 = a94 - a48;
  a83 = a83 + a94;
  a83 = a83 / a27;
  a48 = a1 * a83;
  a48 = a3 + a48;
  a9 = a9 + a48;
  a9 = a2 * a9;
  a9 = a0 + a9;
  res[0][0] = a9;
  a90 = cd_splat(2.0) * a90;
  a90 = a25 + a90;
  a9 = cd_splat(2.0) * a82;
  a90 = a90 + a9;
  a163 = a163 * a16;
  a9 = cd_vif0(a151, a163);
  a9 = a88 + a9;
  a9 = a9 + a89;
  a161 = a18 + a173;
  a186 = a66 + a175;
  a161 = a161 - a186;
  a161 = a30 * a161;
  a186 = a158 * a97;
  a176 = a72 * a182;
  a186 = a186 + a176;
  a176 = a37 * a170;
  a176 = a82 + a176;
  a186 = a186 - a176;
  a186 = a46 * a186;
  a161 = a161 + a186;
  a9 = a9 + a161;
  a186 = a44 + a101;
  a66 = a66 + a80;
  a186 = a186 - a66;
  a186 = a52 * a186;
  a66 = a177 * a118;
  a176 = a96 * a4;
  a66 = a66 + a176;
  a176 = a37 * a180;
  a176 = a82 + a176;
  a66 = a66 - a176;
  a66 = a70 * a66;
  a186 = a186 + a66;
  a9 = a9 + a186;
  a9 = a9 / a27;
  a66 = a1 * a9;
  a66 = a25 + a66;
  a90 = a90 + a66;
  a90 = a2 * a90;
  a90 = a17 + a90;
  res[0][1] = a90;
  a12 = cd_splat(2.0) * a12;
  a12 = a23 + a12;
  a90 = cd_splat(2.0) * a37;
  a12 = a12 + a90;
  a57 = a57 * a163;
  a57 = cd_vif0(a151, a57);
  a54 = a54 * a79;
  a151 = cd_vif0(a151, a54);
  a57 = a57 - a151;
  a57 = a86 + a57;
  a170 = a170 * a161;
  a175 = a175 * a150;
  a170 = a170 - a175;
  a57 = a57 + a170;
  a180 = a180 * a186;
  a80 = a80 * a94;
  a180 = a180 - a80;
  a57 = a57 + a180;
  a57 = a57 / a68;
  a180 = a1 * a57;
  a180 = a23 + a180;
  a12 = a12 + a180;
  a12 = a2 * a12;
  a12 = a8 + a12;
  res[0][2] = a12;
  a40 = cd_splat(2.0) * a40;
  a40 = a51 + a40;
  a12 = cd_splat(2.0) * a97;
  a40 = a40 + a12;
  a12 = a61 * a61;
  a12 = a12 * a108;
  a80 = a106 * a12;
  a80 = a104 + a80;
  a12 = a12 * a111;
  a80 = a80 + a12;
  a12 = a157 * a157;
  a12 = a108 * a12;
  a170 = a106 * a12;
  a80 = a80 + a170;
  a12 = a111 * a12;
  a80 = a80 + a12;
  a12 = a80 + a107;
  a170 = a87 * a87;
  a175 = a116 * a170;
  a151 = a115 * a175;
  a151 = a113 + a151;
  a175 = a175 * a121;
  a151 = a151 + a175;
  a175 = a128 * a128;
  a54 = a116 * a175;
  a79 = a115 * a54;
  a151 = a151 + a79;
  a54 = a121 * a54;
  a151 = a151 + a54;
  a170 = a170 * a122;
  a151 = a151 + a170;
  a175 = a175 * a122;
  a151 = a151 + a175;
  a175 = a108 * a157;
  a170 = a110 * a175;
  a54 = a59 * a170;
  a79 = cd_splat(2.0) * a54;
  a151 = a151 - a79;
  a79 = a61 * a108;
  a163 = a105 * a79;
  a90 = a59 * a163;
  a176 = cd_splat(2.0) * a90;
  a151 = a151 + a176;
  a79 = a110 * a79;
  a176 = a171 * a79;
  a33 = cd_splat(2.0) * a176;
  a151 = a151 + a33;
  a175 = a105 * a175;
  a33 = a171 * a175;
  a189 = cd_splat(2.0) * a33;
  a151 = a151 + a189;
  a151 = a151 + a80;
  a151 = a151 + a129;
  a189 = a151 * a12;
  a90 = a90 - a54;
  a90 = a90 + a176;
  a90 = a90 + a33;
  a90 = a90 + a80;
  a80 = a90 * a90;
  a189 = a189 - a80;
  a12 = a12 / a189;
  a80 = a87 * a120;
  a80 = a80 * a28;
  a80 = a80 * a116;
  a87 = a87 * a127;
  a80 = a80 - a87;
  a87 = cd_splat(2.0) * a61;
  a87 = a87 * a105;
  a87 = a87 * a34;
  a87 = a87 * a108;
  a87 = a87 * a128;
  a87 = a87 * a97;
  a87 = a87 * a182;
  a80 = a80 + a87;
  a87 = a61 * a105;
  a87 = a87 * a34;
  a87 = a87 * a108;
  a87 = a87 * a128;
  a33 = a182 * a182;
  a87 = a87 * a33;
  a80 = a80 + a87;
  a87 = a61 * a110;
  a176 = a87 * a28;
  a176 = a176 * a108;
  a80 = a80 + a176;
  a176 = a114 * a128;
  a80 = a80 + a176;
  a176 = a131 * a128;
  a80 = a80 + a176;
  a176 = a132 * a157;
  a80 = a80 + a176;
  a176 = a133 * a157;
  a80 = a80 + a176;
  a128 = a134 * a128;
  a80 = a80 + a128;
  a128 = a59 * a47;
  a80 = a80 - a128;
  a128 = a97 * a182;
  a128 = cd_splat(2.0) * a128;
  a176 = a128 * a170;
  a176 = a176 * a171;
  a80 = a80 - a176;
  a176 = a170 * a171;
  a176 = a176 * a33;
  a80 = a80 - a176;
  a33 = a59 * a33;
  a176 = a79 * a33;
  a80 = a80 - a176;
  a128 = a59 * a128;
  a176 = a79 * a128;
  a80 = a80 - a176;
  a33 = a175 * a33;
  a80 = a80 - a33;
  a128 = a175 * a128;
  a80 = a80 - a128;
  a61 = a61 * a135;
  a80 = a80 - a61;
  a128 = a123 * a97;
  a80 = a80 + a128;
  a80 = a109 - a80;
  a158 = a158 * a161;
  a173 = a173 * a150;
  a158 = a158 - a173;
  a80 = a80 - a158;
  a12 = a12 * a80;
  a90 = a90 / a189;
  a87 = a87 * a50;
  a158 = a157 * a136;
  a87 = a87 + a158;
  a157 = a157 * a137;
  a87 = a87 + a157;
  a157 = a97 * a97;
  a171 = a171 * a157;
  a170 = a171 * a170;
  a87 = a87 + a170;
  a171 = a171 * a163;
  a87 = a87 - a171;
  a59 = a59 * a157;
  a79 = a79 * a59;
  a87 = a87 + a79;
  a175 = a175 * a59;
  a87 = a87 + a175;
  a87 = a87 - a61;
  a61 = a38 * a182;
  a87 = a87 + a61;
  a87 = a41 - a87;
  a72 = a72 * a161;
  a172 = a172 * a150;
  a72 = a72 - a172;
  a87 = a87 - a72;
  a72 = a90 * a87;
  a12 = a12 - a72;
  a72 = a1 * a12;
  a72 = a51 + a72;
  a40 = a40 + a72;
  a40 = a2 * a40;
  a40 = a32 + a40;
  res[0][3] = a40;
  a126 = cd_splat(2.0) * a126;
  a126 = a53 + a126;
  a40 = cd_splat(2.0) * a182;
  a126 = a126 + a40;
  a151 = a151 / a189;
  a151 = a151 * a87;
  a90 = a90 * a80;
  a151 = a151 - a90;
  a90 = a1 * a151;
  a90 = a53 + a90;
  a126 = a126 + a90;
  a126 = a2 * a126;
  a126 = a36 + a126;
  res[0][4] = a126;
  a64 = cd_splat(2.0) * a64;
  a64 = a75 + a64;
  a126 = cd_splat(2.0) * a118;
  a64 = a64 + a126;
  a126 = a84 * a84;
  a126 = a126 * a141;
  a80 = a139 * a126;
  a80 = a117 + a80;
  a126 = a126 * a144;
  a80 = a80 + a126;
  a126 = a99 * a99;
  a126 = a141 * a126;
  a87 = a139 * a126;
  a80 = a80 + a87;
  a126 = a144 * a126;
  a80 = a80 + a126;
  a126 = a80 + a140;
  a87 = a93 * a93;
  a189 = a149 * a87;
  a40 = a148 * a189;
  a40 = a146 + a40;
  a189 = a189 * a154;
  a40 = a40 + a189;
  a189 = a102 * a102;
  a172 = a149 * a189;
  a150 = a148 * a172;
  a40 = a40 + a150;
  a172 = a154 * a172;
  a40 = a40 + a172;
  a87 = a87 * a155;
  a40 = a40 + a87;
  a189 = a189 * a155;
  a40 = a40 + a189;
  a189 = a141 * a99;
  a87 = a143 * a189;
  a172 = a185 * a87;
  a150 = cd_splat(2.0) * a172;
  a40 = a40 - a150;
  a150 = a84 * a141;
  a161 = a138 * a150;
  a61 = a185 * a161;
  a175 = cd_splat(2.0) * a61;
  a40 = a40 + a175;
  a150 = a143 * a150;
  a175 = a76 * a150;
  a59 = cd_splat(2.0) * a175;
  a40 = a40 + a59;
  a189 = a138 * a189;
  a59 = a76 * a189;
  a79 = cd_splat(2.0) * a59;
  a40 = a40 + a79;
  a40 = a40 + a80;
  a40 = a40 + a162;
  a79 = a40 * a126;
  a61 = a61 - a172;
  a61 = a61 + a175;
  a61 = a61 + a59;
  a61 = a61 + a80;
  a80 = a61 * a61;
  a79 = a79 - a80;
  a126 = a126 / a79;
  a80 = a93 * a153;
  a80 = a80 * a28;
  a80 = a80 * a149;
  a93 = a93 * a160;
  a80 = a80 - a93;
  a93 = cd_splat(2.0) * a84;
  a93 = a93 * a138;
  a93 = a93 * a58;
  a93 = a93 * a141;
  a93 = a93 * a102;
  a93 = a93 * a118;
  a93 = a93 * a4;
  a80 = a80 + a93;
  a93 = a84 * a138;
  a93 = a93 * a58;
  a93 = a93 * a141;
  a93 = a93 * a102;
  a59 = a4 * a4;
  a93 = a93 * a59;
  a80 = a80 + a93;
  a93 = a84 * a143;
  a175 = a93 * a28;
  a175 = a175 * a141;
  a80 = a80 + a175;
  a175 = a147 * a102;
  a80 = a80 + a175;
  a175 = a164 * a102;
  a80 = a80 + a175;
  a175 = a165 * a99;
  a80 = a80 + a175;
  a175 = a166 * a99;
  a80 = a80 + a175;
  a102 = a167 * a102;
  a80 = a80 + a102;
  a102 = a185 * a14;
  a80 = a80 - a102;
  a102 = a118 * a4;
  a102 = cd_splat(2.0) * a102;
  a175 = a102 * a87;
  a175 = a175 * a76;
  a80 = a80 - a175;
  a175 = a87 * a76;
  a175 = a175 * a59;
  a80 = a80 - a175;
  a59 = a185 * a59;
  a175 = a150 * a59;
  a80 = a80 - a175;
  a102 = a185 * a102;
  a175 = a150 * a102;
  a80 = a80 - a175;
  a59 = a189 * a59;
  a80 = a80 - a59;
  a102 = a189 * a102;
  a80 = a80 - a102;
  a84 = a84 * a71;
  a80 = a80 - a84;
  a102 = a156 * a118;
  a80 = a80 + a102;
  a80 = a142 - a80;
  a177 = a177 * a186;
  a101 = a101 * a94;
  a177 = a177 - a101;
  a80 = a80 - a177;
  a126 = a126 * a80;
  a61 = a61 / a79;
  a93 = a93 * a74;
  a177 = a99 * a168;
  a93 = a93 + a177;
  a99 = a99 * a169;
  a93 = a93 + a99;
  a99 = a118 * a118;
  a76 = a76 * a99;
  a87 = a76 * a87;
  a93 = a93 + a87;
  a76 = a76 * a161;
  a93 = a93 - a76;
  a185 = a185 * a99;
  a150 = a150 * a185;
  a93 = a93 + a150;
  a189 = a189 * a185;
  a93 = a93 + a189;
  a93 = a93 - a84;
  a84 = a62 * a4;
  a93 = a93 + a84;
  a93 = a65 - a93;
  a96 = a96 * a186;
  a95 = a95 * a94;
  a96 = a96 - a95;
  a93 = a93 - a96;
  a96 = a61 * a93;
  a126 = a126 - a96;
  a96 = a1 * a126;
  a96 = a75 + a96;
  a64 = a64 + a96;
  a64 = a2 * a64;
  a64 = a56 + a64;
  res[0][5] = a64;
  a159 = cd_splat(2.0) * a159;
  a159 = a77 + a159;
  a64 = cd_splat(2.0) * a4;
  a159 = a159 + a64;
  a40 = a40 / a79;
  a40 = a40 * a93;
  a61 = a61 * a80;
  a40 = a40 - a61;
  a61 = a1 * a40;
  a61 = a77 + a61;
  a159 = a159 + a61;
  a159 = a2 * a159;
  a159 = a60 + a159;
  res[0][6] = a159;
  a91 = cd_splat(2.0) * a91;
  a26 = a26 + a91;
  a83 = cd_splat(2.0) * a83;
  a26 = a26 + a83;
  a73 = a1 * a73;
  a0 = a0 + a73;
  a37 = a1 * a37;
  a8 = a8 + a37;
  a37 = cd_vcos(a8);
  a73 = a37 * a10;
  a8 = cd_vsin(a8);
  a83 = a8 * a13;
  a73 = a73 - a83;
  a83 = a0 + a73;
  a83 = a83 - a15;
  a83 = a7 * a83;
  a82 = a1 * a82;
  a17 = a17 + a82;
  a10 = a8 * a10;
  a13 = a37 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a83 = a83 + a13;
  a13 = -a83;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a83;
  a83 = a180 * a10;
  a83 = a48 - a83;
  a83 = a7 * a83;
  a20 = a180 * a73;
  a20 = a66 + a20;
  a20 = a16 * a20;
  a83 = a83 + a20;
  a22 = a22 * a83;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a97 = a1 * a97;
  a32 = a32 + a97;
  a97 = cd_vcos(a32);
  a29 = a97 * a34;
  a182 = a1 * a182;
  a36 = a36 + a182;
  a36 = a32 + a36;
  a182 = cd_vcos(a36);
  a21 = a182 * a39;
  a22 = a29 + a21;
  a31 = a31 + a22;
  a83 = a37 * a43;
  a20 = a8 * a45;
  a83 = a83 - a20;
  a20 = a0 + a83;
  a31 = a31 - a20;
  a31 = a30 * a31;
  a32 = cd_vsin(a32);
  a20 = a34 * a32;
  a36 = cd_vsin(a36);
  a39 = a39 * a36;
  a82 = a20 + a39;
  a15 = a82 * a72;
  a91 = a39 * a90;
  a15 = a15 + a91;
  a43 = a8 * a43;
  a45 = a37 * a45;
  a43 = a43 + a45;
  a45 = a180 * a43;
  a45 = a48 - a45;
  a15 = a15 + a45;
  a15 = a46 * a15;
  a31 = a31 - a15;
  a5 = a5 + a31;
  a118 = a1 * a118;
  a56 = a56 + a118;
  a118 = cd_vcos(a56);
  a15 = a118 * a58;
  a1 = a1 * a4;
  a60 = a60 + a1;
  a60 = a56 + a60;
  a1 = cd_vcos(a60);
  a4 = a1 * a63;
  a45 = a15 + a4;
  a55 = a55 + a45;
  a91 = a37 * a67;
  a159 = a8 * a69;
  a91 = a91 - a159;
  a0 = a0 + a91;
  a55 = a55 - a0;
  a55 = a52 * a55;
  a56 = cd_vsin(a56);
  a0 = a58 * a56;
  a60 = cd_vsin(a60);
  a63 = a63 * a60;
  a159 = a0 + a63;
  a80 = a159 * a96;
  a93 = a63 * a61;
  a80 = a80 + a93;
  a8 = a8 * a67;
  a37 = a37 * a69;
  a8 = a8 + a37;
  a37 = a180 * a8;
  a48 = a48 - a37;
  a80 = a80 + a48;
  a80 = a70 * a80;
  a55 = a55 - a80;
  a5 = a5 + a55;
  a5 = a5 / a27;
  a26 = a26 + a5;
  a26 = a2 * a26;
  a3 = a3 + a26;
  res[0][7] = a3;
  a85 = cd_splat(2.0) * a85;
  a19 = a19 + a85;
  a9 = cd_splat(2.0) * a9;
  a19 = a19 + a9;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a88 = a88 + a16;
  a88 = a88 + a89;
  a18 = a18 + a82;
  a89 = a17 + a43;
  a18 = a18 - a89;
  a30 = a30 * a18;
  a18 = a22 * a72;
  a89 = a21 * a90;
  a18 = a18 + a89;
  a89 = a180 * a83;
  a89 = a66 + a89;
  a18 = a18 - a89;
  a46 = a46 * a18;
  a30 = a30 + a46;
  a88 = a88 + a30;
  a44 = a44 + a159;
  a17 = a17 + a8;
  a44 = a44 - a17;
  a52 = a52 * a44;
  a44 = a45 * a96;
  a17 = a4 * a61;
  a44 = a44 + a17;
  a180 = a180 * a91;
  a66 = a66 + a180;
  a44 = a44 - a66;
  a70 = a70 * a44;
  a52 = a52 + a70;
  a88 = a88 + a52;
  a88 = a88 / a27;
  a19 = a19 + a88;
  a19 = a2 * a19;
  a25 = a25 + a19;
  res[0][8] = a25;
  a81 = cd_splat(2.0) * a81;
  a11 = a11 + a81;
  a57 = cd_splat(2.0) * a57;
  a11 = a11 + a57;
  a73 = a73 * a6;
  a73 = cd_vif0(a13, a73);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a73 = a73 - a13;
  a86 = a86 + a73;
  a83 = a83 * a30;
  a43 = a43 * a31;
  a83 = a83 - a43;
  a86 = a86 + a83;
  a91 = a91 * a52;
  a8 = a8 * a55;
  a91 = a91 - a8;
  a86 = a86 + a91;
  a86 = a86 / a68;
  a11 = a11 + a86;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][9] = a23;
  a174 = cd_splat(2.0) * a174;
  a112 = a112 + a174;
  a12 = cd_splat(2.0) * a12;
  a112 = a112 + a12;
  a12 = a182 * a182;
  a12 = a12 * a108;
  a174 = a106 * a12;
  a104 = a104 + a174;
  a12 = a12 * a111;
  a104 = a104 + a12;
  a12 = a36 * a36;
  a12 = a108 * a12;
  a106 = a106 * a12;
  a104 = a104 + a106;
  a111 = a111 * a12;
  a104 = a104 + a111;
  a107 = a104 + a107;
  a111 = a97 * a97;
  a12 = a116 * a111;
  a106 = a115 * a12;
  a113 = a113 + a106;
  a12 = a12 * a121;
  a113 = a113 + a12;
  a12 = a32 * a32;
  a106 = a116 * a12;
  a115 = a115 * a106;
  a113 = a113 + a115;
  a121 = a121 * a106;
  a113 = a113 + a121;
  a111 = a111 * a122;
  a113 = a113 + a111;
  a12 = a12 * a122;
  a113 = a113 + a12;
  a12 = a108 * a36;
  a122 = a110 * a12;
  a111 = a29 * a122;
  a121 = cd_splat(2.0) * a111;
  a113 = a113 - a121;
  a121 = a182 * a108;
  a106 = a105 * a121;
  a115 = a29 * a106;
  a174 = cd_splat(2.0) * a115;
  a113 = a113 + a174;
  a121 = a110 * a121;
  a174 = a20 * a121;
  a23 = cd_splat(2.0) * a174;
  a113 = a113 + a23;
  a12 = a105 * a12;
  a23 = a20 * a12;
  a11 = cd_splat(2.0) * a23;
  a113 = a113 + a11;
  a113 = a113 + a104;
  a113 = a113 + a129;
  a129 = a113 * a107;
  a115 = a115 - a111;
  a115 = a115 + a174;
  a115 = a115 + a23;
  a115 = a115 + a104;
  a104 = a115 * a115;
  a129 = a129 - a104;
  a107 = a107 / a129;
  a120 = a97 * a120;
  a120 = a120 * a28;
  a120 = a120 * a116;
  a97 = a97 * a127;
  a120 = a120 - a97;
  a97 = cd_splat(2.0) * a182;
  a97 = a97 * a105;
  a97 = a97 * a34;
  a97 = a97 * a108;
  a97 = a97 * a32;
  a97 = a97 * a72;
  a97 = a97 * a90;
  a120 = a120 + a97;
  a105 = a182 * a105;
  a105 = a105 * a34;
  a105 = a105 * a108;
  a105 = a105 * a32;
  a34 = a90 * a90;
  a105 = a105 * a34;
  a120 = a120 + a105;
  a110 = a182 * a110;
  a105 = a110 * a28;
  a105 = a105 * a108;
  a120 = a120 + a105;
  a114 = a114 * a32;
  a120 = a120 + a114;
  a131 = a131 * a32;
  a120 = a120 + a131;
  a132 = a132 * a36;
  a120 = a120 + a132;
  a133 = a133 * a36;
  a120 = a120 + a133;
  a134 = a134 * a32;
  a120 = a120 + a134;
  a47 = a29 * a47;
  a120 = a120 - a47;
  a47 = a72 * a90;
  a47 = cd_splat(2.0) * a47;
  a134 = a47 * a122;
  a134 = a134 * a20;
  a120 = a120 - a134;
  a134 = a122 * a20;
  a134 = a134 * a34;
  a120 = a120 - a134;
  a34 = a29 * a34;
  a134 = a121 * a34;
  a120 = a120 - a134;
  a47 = a29 * a47;
  a134 = a121 * a47;
  a120 = a120 - a134;
  a34 = a12 * a34;
  a120 = a120 - a34;
  a47 = a12 * a47;
  a120 = a120 - a47;
  a182 = a182 * a135;
  a120 = a120 - a182;
  a123 = a123 * a72;
  a120 = a120 + a123;
  a109 = a109 - a120;
  a22 = a22 * a30;
  a82 = a82 * a31;
  a22 = a22 - a82;
  a109 = a109 - a22;
  a107 = a107 * a109;
  a115 = a115 / a129;
  a110 = a110 * a50;
  a136 = a36 * a136;
  a110 = a110 + a136;
  a36 = a36 * a137;
  a110 = a110 + a36;
  a72 = a72 * a72;
  a20 = a20 * a72;
  a122 = a20 * a122;
  a110 = a110 + a122;
  a20 = a20 * a106;
  a110 = a110 - a20;
  a29 = a29 * a72;
  a121 = a121 * a29;
  a110 = a110 + a121;
  a12 = a12 * a29;
  a110 = a110 + a12;
  a110 = a110 - a182;
  a38 = a38 * a90;
  a110 = a110 + a38;
  a41 = a41 - a110;
  a21 = a21 * a30;
  a39 = a39 * a31;
  a21 = a21 - a39;
  a41 = a41 - a21;
  a21 = a115 * a41;
  a107 = a107 - a21;
  a112 = a112 + a107;
  a112 = a2 * a112;
  a51 = a51 + a112;
  res[0][10] = a51;
  a178 = cd_splat(2.0) * a178;
  a119 = a119 + a178;
  a151 = cd_splat(2.0) * a151;
  a119 = a119 + a151;
  a113 = a113 / a129;
  a113 = a113 * a41;
  a115 = a115 * a109;
  a113 = a113 - a115;
  a119 = a119 + a113;
  a119 = a2 * a119;
  a53 = a53 + a119;
  res[0][11] = a53;
  a181 = cd_splat(2.0) * a181;
  a145 = a145 + a181;
  a126 = cd_splat(2.0) * a126;
  a145 = a145 + a126;
  a126 = a1 * a1;
  a126 = a126 * a141;
  a181 = a139 * a126;
  a117 = a117 + a181;
  a126 = a126 * a144;
  a117 = a117 + a126;
  a126 = a60 * a60;
  a126 = a141 * a126;
  a139 = a139 * a126;
  a117 = a117 + a139;
  a144 = a144 * a126;
  a117 = a117 + a144;
  a140 = a117 + a140;
  a144 = a118 * a118;
  a126 = a149 * a144;
  a139 = a148 * a126;
  a146 = a146 + a139;
  a126 = a126 * a154;
  a146 = a146 + a126;
  a126 = a56 * a56;
  a139 = a149 * a126;
  a148 = a148 * a139;
  a146 = a146 + a148;
  a154 = a154 * a139;
  a146 = a146 + a154;
  a144 = a144 * a155;
  a146 = a146 + a144;
  a126 = a126 * a155;
  a146 = a146 + a126;
  a126 = a141 * a60;
  a155 = a143 * a126;
  a144 = a15 * a155;
  a154 = cd_splat(2.0) * a144;
  a146 = a146 - a154;
  a154 = a1 * a141;
  a139 = a138 * a154;
  a148 = a15 * a139;
  a181 = cd_splat(2.0) * a148;
  a146 = a146 + a181;
  a154 = a143 * a154;
  a181 = a0 * a154;
  a53 = cd_splat(2.0) * a181;
  a146 = a146 + a53;
  a126 = a138 * a126;
  a53 = a0 * a126;
  a119 = cd_splat(2.0) * a53;
  a146 = a146 + a119;
  a146 = a146 + a117;
  a146 = a146 + a162;
  a162 = a146 * a140;
  a148 = a148 - a144;
  a148 = a148 + a181;
  a148 = a148 + a53;
  a148 = a148 + a117;
  a117 = a148 * a148;
  a162 = a162 - a117;
  a140 = a140 / a162;
  a153 = a118 * a153;
  a153 = a153 * a28;
  a153 = a153 * a149;
  a118 = a118 * a160;
  a153 = a153 - a118;
  a118 = cd_splat(2.0) * a1;
  a118 = a118 * a138;
  a118 = a118 * a58;
  a118 = a118 * a141;
  a118 = a118 * a56;
  a118 = a118 * a96;
  a118 = a118 * a61;
  a153 = a153 + a118;
  a138 = a1 * a138;
  a138 = a138 * a58;
  a138 = a138 * a141;
  a138 = a138 * a56;
  a58 = a61 * a61;
  a138 = a138 * a58;
  a153 = a153 + a138;
  a143 = a1 * a143;
  a28 = a143 * a28;
  a28 = a28 * a141;
  a153 = a153 + a28;
  a147 = a147 * a56;
  a153 = a153 + a147;
  a164 = a164 * a56;
  a153 = a153 + a164;
  a165 = a165 * a60;
  a153 = a153 + a165;
  a166 = a166 * a60;
  a153 = a153 + a166;
  a167 = a167 * a56;
  a153 = a153 + a167;
  a14 = a15 * a14;
  a153 = a153 - a14;
  a14 = a96 * a61;
  a14 = cd_splat(2.0) * a14;
  a167 = a14 * a155;
  a167 = a167 * a0;
  a153 = a153 - a167;
  a167 = a155 * a0;
  a167 = a167 * a58;
  a153 = a153 - a167;
  a58 = a15 * a58;
  a167 = a154 * a58;
  a153 = a153 - a167;
  a14 = a15 * a14;
  a167 = a154 * a14;
  a153 = a153 - a167;
  a58 = a126 * a58;
  a153 = a153 - a58;
  a14 = a126 * a14;
  a153 = a153 - a14;
  a1 = a1 * a71;
  a153 = a153 - a1;
  a156 = a156 * a96;
  a153 = a153 + a156;
  a142 = a142 - a153;
  a45 = a45 * a52;
  a159 = a159 * a55;
  a45 = a45 - a159;
  a142 = a142 - a45;
  a140 = a140 * a142;
  a148 = a148 / a162;
  a143 = a143 * a74;
  a168 = a60 * a168;
  a143 = a143 + a168;
  a60 = a60 * a169;
  a143 = a143 + a60;
  a96 = a96 * a96;
  a0 = a0 * a96;
  a155 = a0 * a155;
  a143 = a143 + a155;
  a0 = a0 * a139;
  a143 = a143 - a0;
  a15 = a15 * a96;
  a154 = a154 * a15;
  a143 = a143 + a154;
  a126 = a126 * a15;
  a143 = a143 + a126;
  a143 = a143 - a1;
  a62 = a62 * a61;
  a143 = a143 + a62;
  a65 = a65 - a143;
  a4 = a4 * a52;
  a63 = a63 * a55;
  a4 = a4 - a63;
  a65 = a65 - a4;
  a4 = a148 * a65;
  a140 = a140 - a4;
  a145 = a145 + a140;
  a145 = a2 * a145;
  a75 = a75 + a145;
  res[0][12] = a75;
  a92 = cd_splat(2.0) * a92;
  a152 = a152 + a92;
  a40 = cd_splat(2.0) * a40;
  a152 = a152 + a40;
  a146 = a146 / a162;
  a146 = a146 * a65;
  a148 = a148 * a142;
  a146 = a146 - a148;
  a152 = a152 + a146;
  a2 = a2 * a152;
  a77 = a77 + a2;
  res[0][13] = a77;
}
static void two_arm_bar_FF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18;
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
  a5 = arg[0][10];
  a2 = a4 * a5;
  a15 = arg[0][11];
  a7 = a7 * a15;
  a2 = a2 + a7;
  a7 = arg[0][7];
  a16 = arg[0][9];
  a11 = a9 * a11;
  a13 = a10 * a13;
  a11 = a11 + a13;
  a13 = a16 * a11;
  a13 = a7 - a13;
  a2 = a2 + a13;
  a2 = a14 * a2;
  a1 = a1 - a2;
  res[0][0] = a1;
  a1 = arg[3][1];
  a1 = a1 + a4;
  a4 = arg[0][1];
  a11 = a4 + a11;
  a1 = a1 - a11;
  a0 = a0 * a1;
  a3 = a3 * a5;
  a6 = a6 * a15;
  a3 = a3 + a6;
  a6 = arg[0][8];
  a12 = a16 * a12;
  a12 = a6 + a12;
  a3 = a3 - a12;
  a14 = a14 * a3;
  a0 = a0 + a14;
  res[0][1] = a0;
  a0 = arg[3][35];
  a14 = arg[3][21];
  a3 = arg[0][5];
  a12 = cd_vcos(a3);
  a15 = arg[3][23];
  a12 = a12 * a15;
  a5 = arg[0][6];
  a5 = a3 + a5;
  a1 = cd_vcos(a5);
  a11 = arg[3][24];
  a1 = a1 * a11;
  a12 = a12 + a1;
  a14 = a14 + a12;
  a2 = arg[3][33];
  a13 = a10 * a2;
  a17 = arg[3][34];
  a18 = a9 * a17;
  a13 = a13 - a18;
  a8 = a8 + a13;
  a14 = a14 - a8;
  a14 = a0 * a14;
  a8 = arg[3][36];
  a3 = cd_vsin(a3);
  a15 = a15 * a3;
  a5 = cd_vsin(a5);
  a11 = a11 * a5;
  a15 = a15 + a11;
  a5 = arg[0][12];
  a3 = a15 * a5;
  a18 = arg[0][13];
  a11 = a11 * a18;
  a3 = a3 + a11;
  a9 = a9 * a2;
  a10 = a10 * a17;
  a9 = a9 + a10;
  a10 = a16 * a9;
  a7 = a7 - a10;
  a3 = a3 + a7;
  a3 = a8 * a3;
  a14 = a14 - a3;
  res[0][2] = a14;
  a14 = arg[3][22];
  a14 = a14 + a15;
  a4 = a4 + a9;
  a14 = a14 - a4;
  a0 = a0 * a14;
  a12 = a12 * a5;
  a1 = a1 * a18;
  a12 = a12 + a1;
  a16 = a16 * a13;
  a6 = a6 + a16;
  a12 = a12 - a6;
  a8 = a8 * a12;
  a0 = a0 + a8;
  res[0][3] = a0;
}
static void two_arm_bar_FF_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61;
  a0 = arg[0][3];
  res[0][0] = a0;
  a1 = arg[0][4];
  res[0][1] = a1;
  a2 = arg[0][5];
  res[0][2] = a2;
  a3 = arg[0][6];
  res[0][3] = a3;
  a4 = arg[0][0];
  res[0][4] = a4;
  a5 = arg[0][1];
  res[0][5] = a5;
  a6 = arg[0][2];
  res[0][6] = a6;
  a7 = arg[0][10];
  res[0][7] = a7;
  a8 = arg[0][11];
  res[0][8] = a8;
  a9 = arg[0][12];
  res[0][9] = a9;
  a10 = arg[0][13];
  res[0][10] = a10;
  a11 = arg[0][7];
  res[0][11] = a11;
  a12 = arg[0][8];
  res[0][12] = a12;
  a13 = arg[0][9];
  res[0][13] = a13;
  a14 = arg[4][14];
  a15 = arg[4][0];
  a16 = cd_vcos(a0);
  a17 = arg[4][2];
  a18 = a16 * a17;
  a1 = a0 + a1;
  a19 = cd_vcos(a1);
  a20 = arg[4][3];
  a21 = a19 * a20;
  a22 = a18 + a21;
  a23 = a15 + a22;
  a24 = cd_vcos(a6);
  a25 = arg[4][12];
  a26 = a24 * a25;
  a6 = cd_vsin(a6);
  a27 = arg[4][13];
  a28 = a6 * a27;
  a26 = a26 - a28;
  a28 = a4 + a26;
  a28 = a23 - a28;
  a29 = a14 * a28;
  a30 = arg[4][15];
  a0 = cd_vsin(a0);
  a31 = a17 * a0;
  a1 = cd_vsin(a1);
  a20 = a20 * a1;
  a32 = a31 + a20;
  a33 = a32 * a7;
  a20 = a20 * a8;
  a33 = a33 + a20;
  a25 = a6 * a25;
  a27 = a24 * a27;
  a25 = a25 + a27;
  a27 = a13 * a25;
  a27 = a11 - a27;
  a33 = a33 + a27;
  a33 = a30 * a33;
  a29 = a29 - a33;
  res[0][14] = a29;
  a33 = arg[4][1];
  a32 = a33 + a32;
  a27 = a5 + a25;
  a27 = a32 - a27;
  a20 = a14 * a27;
  a22 = a22 * a7;
  a21 = a21 * a8;
  a22 = a22 + a21;
  a21 = a13 * a26;
  a21 = a12 + a21;
  a22 = a22 - a21;
  a30 = a30 * a22;
  a20 = a20 + a30;
  res[0][15] = a20;
  a30 = arg[4][35];
  a22 = arg[4][21];
  a21 = cd_vcos(a2);
  a34 = arg[4][23];
  a35 = a21 * a34;
  a3 = a2 + a3;
  a36 = cd_vcos(a3);
  a37 = arg[4][24];
  a38 = a36 * a37;
  a39 = a35 + a38;
  a40 = a22 + a39;
  a41 = arg[4][33];
  a42 = a24 * a41;
  a43 = arg[4][34];
  a44 = a6 * a43;
  a42 = a42 - a44;
  a44 = a4 + a42;
  a44 = a40 - a44;
  a45 = a30 * a44;
  a46 = arg[4][36];
  a2 = cd_vsin(a2);
  a47 = a34 * a2;
  a3 = cd_vsin(a3);
  a37 = a37 * a3;
  a48 = a47 + a37;
  a49 = a48 * a9;
  a37 = a37 * a10;
  a49 = a49 + a37;
  a41 = a6 * a41;
  a43 = a24 * a43;
  a41 = a41 + a43;
  a43 = a13 * a41;
  a43 = a11 - a43;
  a49 = a49 + a43;
  a49 = a46 * a49;
  a45 = a45 - a49;
  res[0][16] = a45;
  a49 = arg[4][22];
  a48 = a49 + a48;
  a43 = a5 + a41;
  a43 = a48 - a43;
  a37 = a30 * a43;
  a39 = a39 * a9;
  a38 = a38 * a10;
  a39 = a39 + a38;
  a38 = a13 * a42;
  a38 = a12 + a38;
  a39 = a39 - a38;
  a46 = a46 * a39;
  a37 = a37 + a46;
  res[0][17] = a37;
  a42 = a42 - a26;
  a26 = a42 * a42;
  a41 = a41 - a25;
  a25 = a41 * a41;
  a26 = a26 + a25;
  a26 = cd_vsqrt(a26);
  a42 = a42 / a26;
  a25 = a42 * a42;
  a41 = a41 / a26;
  a26 = a41 * a41;
  a46 = a25 + a26;
  a46 = a46 + a25;
  a46 = a46 + a26;
  a42 = a42 / a46;
  a45 = a42 * a45;
  a42 = a42 * a29;
  a41 = a41 / a46;
  a20 = a41 * a20;
  a42 = a42 + a20;
  a45 = a45 - a42;
  a41 = a41 * a37;
  a45 = a45 + a41;
  res[0][18] = a45;
  a45 = cd_splat(0.5);
  a41 = arg[4][42];
  a37 = a45 * a41;
  a42 = a11 * a11;
  a20 = a12 * a12;
  a42 = a42 + a20;
  a37 = a37 * a42;
  a42 = arg[4][43];
  a42 = a45 * a42;
  a20 = a13 * a13;
  a42 = a42 * a20;
  a37 = a37 + a42;
  a42 = arg[4][44];
  a20 = a42 * a4;
  a46 = arg[4][45];
  a29 = a46 * a5;
  a20 = a20 + a29;
  a41 = a41 * a20;
  a37 = a37 - a41;
  a41 = arg[4][6];
  a20 = a7 * a7;
  a29 = a45 * a20;
  a41 = a41 * a29;
  a26 = arg[4][7];
  a25 = a26 * a29;
  a41 = a41 + a25;
  a25 = a8 * a8;
  a39 = a45 * a25;
  a38 = a26 * a39;
  a41 = a41 + a38;
  a7 = a7 * a8;
  a26 = a26 * a7;
  a41 = a41 + a26;
  a26 = a31 * a20;
  a8 = arg[4][11];
  a38 = arg[4][5];
  a50 = a19 * a38;
  a51 = a8 * a50;
  a52 = a26 * a51;
  a41 = a41 + a52;
  a52 = arg[4][10];
  a53 = a38 * a1;
  a54 = a52 * a53;
  a26 = a26 * a54;
  a41 = a41 + a26;
  a26 = arg[4][8];
  a55 = a26 * a26;
  a56 = arg[4][4];
  a57 = a16 * a16;
  a58 = a56 * a57;
  a59 = a55 * a58;
  a59 = a59 * a29;
  a41 = a41 + a59;
  a59 = arg[4][9];
  a60 = a59 * a59;
  a58 = a58 * a60;
  a58 = a58 * a29;
  a41 = a41 + a58;
  a58 = a0 * a0;
  a61 = a56 * a58;
  a55 = a55 * a61;
  a55 = a55 * a29;
  a41 = a41 + a55;
  a60 = a60 * a61;
  a60 = a60 * a29;
  a41 = a41 + a60;
  a17 = a17 * a17;
  a17 = a17 * a38;
  a57 = a57 * a17;
  a57 = a57 * a29;
  a41 = a41 + a57;
  a58 = a58 * a17;
  a58 = a58 * a29;
  a41 = a41 + a58;
  a53 = a8 * a53;
  a58 = a18 * a20;
  a17 = a53 * a58;
  a41 = a41 - a17;
  a53 = a18 * a53;
  a53 = a53 * a7;
  a41 = a41 - a53;
  a50 = a52 * a50;
  a58 = a50 * a58;
  a41 = a41 + a58;
  a50 = a18 * a50;
  a50 = a50 * a7;
  a41 = a41 + a50;
  a51 = a31 * a51;
  a51 = a51 * a7;
  a41 = a41 + a51;
  a54 = a31 * a54;
  a54 = a54 * a7;
  a41 = a41 + a54;
  a54 = a52 * a52;
  a51 = a19 * a19;
  a51 = a51 * a38;
  a50 = a54 * a51;
  a58 = a50 * a29;
  a41 = a41 + a58;
  a58 = a50 * a39;
  a41 = a41 + a58;
  a50 = a50 * a7;
  a41 = a41 + a50;
  a50 = a8 * a8;
  a51 = a51 * a50;
  a58 = a51 * a29;
  a41 = a41 + a58;
  a58 = a51 * a39;
  a41 = a41 + a58;
  a51 = a51 * a7;
  a41 = a41 + a51;
  a51 = a1 * a1;
  a51 = a38 * a51;
  a54 = a54 * a51;
  a58 = a54 * a29;
  a41 = a41 + a58;
  a58 = a54 * a39;
  a41 = a41 + a58;
  a54 = a54 * a7;
  a41 = a41 + a54;
  a50 = a50 * a51;
  a29 = a50 * a29;
  a41 = a41 + a29;
  a39 = a50 * a39;
  a41 = a41 + a39;
  a50 = a50 * a7;
  a41 = a41 + a50;
  a50 = arg[4][19];
  a50 = a50 * a20;
  a20 = arg[4][20];
  a20 = a20 * a25;
  a50 = a50 + a20;
  a50 = a45 * a50;
  a41 = a41 + a50;
  a37 = a37 + a41;
  a41 = a59 * a42;
  a41 = a41 * a56;
  a41 = a41 * a0;
  a50 = a16 * a26;
  a50 = a50 * a42;
  a50 = a50 * a56;
  a16 = a16 * a59;
  a59 = a46 * a56;
  a16 = a16 * a59;
  a50 = a50 + a16;
  a16 = a42 * a38;
  a20 = a52 * a16;
  a20 = a19 * a20;
  a50 = a50 + a20;
  a20 = a46 * a38;
  a25 = a8 * a20;
  a19 = a19 * a25;
  a50 = a50 + a19;
  a41 = a41 - a50;
  a8 = a8 * a42;
  a8 = a8 * a38;
  a8 = a8 * a1;
  a41 = a41 + a8;
  a15 = a15 * a42;
  a8 = a56 * a15;
  a41 = a41 - a8;
  a33 = a33 * a46;
  a56 = a56 * a33;
  a41 = a41 - a56;
  a15 = a38 * a15;
  a41 = a41 - a15;
  a38 = a38 * a33;
  a41 = a41 - a38;
  a26 = a26 * a59;
  a0 = a0 * a26;
  a41 = a41 - a0;
  a52 = a52 * a20;
  a1 = a1 * a52;
  a41 = a41 - a1;
  a18 = a18 * a16;
  a41 = a41 - a18;
  a31 = a31 * a20;
  a41 = a41 - a31;
  a37 = a37 + a41;
  a14 = a45 * a14;
  a28 = a28 * a28;
  a27 = a27 * a27;
  a28 = a28 + a27;
  a14 = a14 * a28;
  a37 = a37 + a14;
  a14 = arg[4][27];
  a28 = a9 * a9;
  a27 = a45 * a28;
  a14 = a14 * a27;
  a41 = arg[4][28];
  a31 = a41 * a27;
  a14 = a14 + a31;
  a31 = a10 * a10;
  a20 = a45 * a31;
  a18 = a41 * a20;
  a14 = a14 + a18;
  a9 = a9 * a10;
  a41 = a41 * a9;
  a14 = a14 + a41;
  a41 = a47 * a28;
  a10 = arg[4][32];
  a18 = arg[4][26];
  a16 = a36 * a18;
  a1 = a10 * a16;
  a52 = a41 * a1;
  a14 = a14 + a52;
  a52 = arg[4][31];
  a0 = a18 * a3;
  a26 = a52 * a0;
  a41 = a41 * a26;
  a14 = a14 + a41;
  a41 = arg[4][29];
  a59 = a41 * a41;
  a38 = arg[4][25];
  a33 = a21 * a21;
  a15 = a38 * a33;
  a56 = a59 * a15;
  a56 = a56 * a27;
  a14 = a14 + a56;
  a56 = arg[4][30];
  a8 = a56 * a56;
  a15 = a15 * a8;
  a15 = a15 * a27;
  a14 = a14 + a15;
  a15 = a2 * a2;
  a50 = a38 * a15;
  a59 = a59 * a50;
  a59 = a59 * a27;
  a14 = a14 + a59;
  a8 = a8 * a50;
  a8 = a8 * a27;
  a14 = a14 + a8;
  a34 = a34 * a34;
  a34 = a34 * a18;
  a33 = a33 * a34;
  a33 = a33 * a27;
  a14 = a14 + a33;
  a15 = a15 * a34;
  a15 = a15 * a27;
  a14 = a14 + a15;
  a0 = a10 * a0;
  a15 = a35 * a28;
  a34 = a0 * a15;
  a14 = a14 - a34;
  a0 = a35 * a0;
  a0 = a0 * a9;
  a14 = a14 - a0;
  a16 = a52 * a16;
  a15 = a16 * a15;
  a14 = a14 + a15;
  a16 = a35 * a16;
  a16 = a16 * a9;
  a14 = a14 + a16;
  a1 = a47 * a1;
  a1 = a1 * a9;
  a14 = a14 + a1;
  a26 = a47 * a26;
  a26 = a26 * a9;
  a14 = a14 + a26;
  a26 = a52 * a52;
  a1 = a36 * a36;
  a1 = a1 * a18;
  a16 = a26 * a1;
  a15 = a16 * a27;
  a14 = a14 + a15;
  a15 = a16 * a20;
  a14 = a14 + a15;
  a16 = a16 * a9;
  a14 = a14 + a16;
  a16 = a10 * a10;
  a1 = a1 * a16;
  a15 = a1 * a27;
  a14 = a14 + a15;
  a15 = a1 * a20;
  a14 = a14 + a15;
  a1 = a1 * a9;
  a14 = a14 + a1;
  a1 = a3 * a3;
  a1 = a18 * a1;
  a26 = a26 * a1;
  a15 = a26 * a27;
  a14 = a14 + a15;
  a15 = a26 * a20;
  a14 = a14 + a15;
  a26 = a26 * a9;
  a14 = a14 + a26;
  a16 = a16 * a1;
  a27 = a16 * a27;
  a14 = a14 + a27;
  a20 = a16 * a20;
  a14 = a14 + a20;
  a16 = a16 * a9;
  a14 = a14 + a16;
  a16 = arg[4][40];
  a16 = a16 * a28;
  a28 = arg[4][41];
  a28 = a28 * a31;
  a16 = a16 + a28;
  a16 = a45 * a16;
  a14 = a14 + a16;
  a37 = a37 + a14;
  a14 = a56 * a42;
  a14 = a14 * a38;
  a14 = a14 * a2;
  a16 = a21 * a41;
  a16 = a16 * a42;
  a16 = a16 * a38;
  a21 = a21 * a56;
  a56 = a46 * a38;
  a21 = a21 * a56;
  a16 = a16 + a21;
  a21 = a42 * a18;
  a28 = a52 * a21;
  a28 = a36 * a28;
  a16 = a16 + a28;
  a28 = a46 * a18;
  a31 = a10 * a28;
  a36 = a36 * a31;
  a16 = a16 + a36;
  a14 = a14 - a16;
  a10 = a10 * a42;
  a10 = a10 * a18;
  a10 = a10 * a3;
  a14 = a14 + a10;
  a22 = a22 * a42;
  a42 = a38 * a22;
  a14 = a14 - a42;
  a49 = a49 * a46;
  a38 = a38 * a49;
  a14 = a14 - a38;
  a22 = a18 * a22;
  a14 = a14 - a22;
  a18 = a18 * a49;
  a14 = a14 - a18;
  a41 = a41 * a56;
  a2 = a2 * a41;
  a14 = a14 - a2;
  a52 = a52 * a28;
  a3 = a3 * a52;
  a14 = a14 - a3;
  a35 = a35 * a21;
  a14 = a14 - a35;
  a47 = a47 * a28;
  a14 = a14 - a47;
  a37 = a37 + a14;
  a45 = a45 * a30;
  a44 = a44 * a44;
  a43 = a43 * a43;
  a44 = a44 + a43;
  a45 = a45 * a44;
  a37 = a37 + a45;
  res[0][19] = a37;
  a37 = cd_splat(0.0);
  res[0][20] = a37;
  res[0][21] = a23;
  res[0][22] = a32;
  res[0][23] = a40;
  res[0][24] = a48;
  a48 = arg[5][0];
  a40 = arg[5][4];
  a32 = a24 * a40;
  a23 = arg[5][5];
  a45 = a6 * a23;
  a32 = a32 - a45;
  a4 = a4 + a32;
  a45 = arg[5][2];
  a45 = a4 - a45;
  a45 = a48 * a45;
  a44 = arg[5][1];
  a6 = a6 * a40;
  a24 = a24 * a23;
  a6 = a6 + a24;
  a5 = a5 + a6;
  a24 = arg[5][3];
  a24 = a5 - a24;
  a24 = a44 * a24;
  a45 = a45 + a24;
  a24 = -a45;
  a23 = cd_b2d(a37 < a24);
  a40 = arg[5][6];
  a40 = a40 * a45;
  a45 = arg[5][7];
  a6 = a13 * a6;
  a11 = a11 - a6;
  a11 = a48 * a11;
  a13 = a13 * a32;
  a12 = a12 + a13;
  a12 = a44 * a12;
  a11 = a11 + a12;
  a45 = a45 * a11;
  a40 = a40 + a45;
  a40 = -a40;
  a37 = cd_vfmax(a37, a40);
  a48 = a37 * a48;
  a48 = cd_vif0(a23, a48);
  res[0][25] = a48;
  a37 = a37 * a44;
  a23 = cd_vif0(a23, a37);
  res[0][26] = a23;
  res[0][27] = a4;
  res[0][28] = a5;
  res[0][29] = a24;
}
/* Lane kernels of two_arm_bar_control_batch.c (linked into the same library). */
void two_arm_bar_path_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_wall_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_FF, scalar and batch (template derive/templates/run_common.c).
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
#define two_arm_bar_FF_NA 2
#define two_arm_bar_FF_NQ 7
#define two_arm_bar_FF_NZ 7
#define two_arm_bar_FF_NY (2 * 7)
#define two_arm_bar_FF_NL 1
#define two_arm_bar_FF_NP 46

/* Record offsets (two_arm_bar_FF_R_<signal>) and metric indices (two_arm_bar_FF_M_<metric>), generated from the
 * one declaration in coopdyn.signals. */
#define two_arm_bar_FF_R_q 0
#define two_arm_bar_FF_R_qd 7
#define two_arm_bar_FF_R_f_grasp 14
#define two_arm_bar_FF_R_internal 18
#define two_arm_bar_FF_R_energy 19
#define two_arm_bar_FF_R_constraint_residual 20
#define two_arm_bar_FF_R_ee_pos 21
#define two_arm_bar_FF_R_f_contact 25
#define two_arm_bar_FF_R_contact_point 27
#define two_arm_bar_FF_R_penetration 29
#define two_arm_bar_FF_R_pose_des 30
#define two_arm_bar_FF_R_vel_des 33
#define two_arm_bar_FF_R_acc_des 36
#define two_arm_bar_FF_R_ee_pos_des 39
#define two_arm_bar_FF_R_internal_des 43
#define two_arm_bar_FF_R_tau_cmd 44
#define two_arm_bar_FF_R_tau 48
#define two_arm_bar_FF_R_saturated 52
#define two_arm_bar_FF_R_END 56
#define two_arm_bar_FF_M_pos_err_max 0
#define two_arm_bar_FF_M_pos_err_rms 1
#define two_arm_bar_FF_M_phi_err_max 2
#define two_arm_bar_FF_M_y_err_steady 3
#define two_arm_bar_FF_M_phi_err_steady 4
#define two_arm_bar_FF_M_ee_err_max 5
#define two_arm_bar_FF_M_ee_err_rms 6
#define two_arm_bar_FF_M_contact_force_peak 7
#define two_arm_bar_FF_M_contact_force_steady 8
#define two_arm_bar_FF_M_contact_start 9
#define two_arm_bar_FF_M_internal_err_max 10
#define two_arm_bar_FF_M_internal_err_rms 11
#define two_arm_bar_FF_M_internal_err_peak_time 12
#define two_arm_bar_FF_M_internal_err_max_post_impact 13
#define two_arm_bar_FF_M_err_max_inflection 14
#define two_arm_bar_FF_M_grasp_force_peak 15
#define two_arm_bar_FF_M_torque_peak 16
#define two_arm_bar_FF_M_saturation_time_max 17
#define two_arm_bar_FF_M_constraint_residual_max 18
#define two_arm_bar_FF_M_vel_err_steady_max 19
#define two_arm_bar_FF_M_omega_err_steady_max 20
#define two_arm_bar_FF_M_energy_max 21
#define two_arm_bar_FF_M_energy_final 22
#define two_arm_bar_FF_M_phi_err_rms 23
#define two_arm_bar_FF_M_pose_err_sq 24
#define two_arm_bar_FF_M_ee_err_sq 25
#define two_arm_bar_FF_M_internal_err_sq 26
#define two_arm_bar_FF_M_torque_sq 27
#define two_arm_bar_FF_M_contact_force_sq 28
#define two_arm_bar_FF_M_END 29

static const int two_arm_bar_FF_rigid[2] = {0, 0};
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

static const int two_arm_bar_FF_arm_of[4] = {0, 0, 1, 1};     /* arm of each joint */
static const int two_arm_bar_FF_wrench_of[2] = {0, 2};  /* offset of each arm's grasp wrench */

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long two_arm_bar_FF_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 2; ++i) {
    if (two_arm_bar_FF_rigid[i]) {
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
static long long two_arm_bar_FF_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 2; ++i)
    if (two_arm_bar_FF_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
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
} two_arm_bar_FF_acc;

static void two_arm_bar_FF_acc_init(two_arm_bar_FF_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void two_arm_bar_FF_acc_row(two_arm_bar_FF_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 2, NQ = 7, NL = 1, NJ = 4, NF = 4, NC = 1 };  /* NC contact pairs */
  const casadi_real *mq = row0 + two_arm_bar_FF_R_q, *mqd = row0 + two_arm_bar_FF_R_qd, *mf = row0 + two_arm_bar_FF_R_f_grasp;
  const casadi_real *mt = row0 + two_arm_bar_FF_R_internal, *mres = row0 + two_arm_bar_FF_R_constraint_residual;
  const casadi_real *mee = row0 + two_arm_bar_FF_R_ee_pos, *mfc = row0 + two_arm_bar_FF_R_f_contact, *mpen = row0 + two_arm_bar_FF_R_penetration;
  const casadi_real *pose_des = row0 + two_arm_bar_FF_R_pose_des, *vel_des = row0 + two_arm_bar_FF_R_vel_des;
  const casadi_real *ee_des = row0 + two_arm_bar_FF_R_ee_pos_des, *t_des = row0 + two_arm_bar_FF_R_internal_des;
  const casadi_real *tau = row0 + two_arm_bar_FF_R_tau, energy = row0[two_arm_bar_FF_R_energy];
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
    const casadi_real* fi = mf + two_arm_bar_FF_wrench_of[i];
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
    if (fabs(tau[i]) > a->tau_arm[two_arm_bar_FF_arm_of[i]]) a->tau_arm[two_arm_bar_FF_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void two_arm_bar_FF_acc_finish(const two_arm_bar_FF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 2, NL = 1, NJ = 4 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
#define M_(name) metrics[two_arm_bar_FF_M_##name]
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
  for (i = 0; i < NA; ++i) metrics[two_arm_bar_FF_M_END + i] = a->tau_arm[i], metrics[two_arm_bar_FF_M_END + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[two_arm_bar_FF_M_END + NA + two_arm_bar_FF_arm_of[i]]) metrics[two_arm_bar_FF_M_END + NA + two_arm_bar_FF_arm_of[i]] = sat_time[i];
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of two_arm_bar_FF with a control law (template derive/templates/batch_loop.c):
 * law->f_v is the law's lane kernel (its own library, compiled with the same lane count).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_FF_law_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (NJ), p (NP), lp (law->nlp), sched (NSCH), task_data (ntask, all members
 * of one kind: runtime/tasks.py),
 * wp (NWP), w_ext (3), tau_max (NJ), measure (1), mpar (6); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_FF_law_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (NJ), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * sens: the sensitivities' hooks (cd_sens_v_t, run_common.c), NULL in a plain batch.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_FF_law_batch(
    const cd_law_t* law, long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* lp, const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics, const cd_sens_v_t* sens)
{
  enum { W = CD_LANES, NA = 2, NJ = 4, NF = 4, NQ = 7, NY = 2 * 7, NL = 1, NBASE = 56, NPLANT = 30,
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
    two_arm_bar_FF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_FF_acc_init(&acc[l]);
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
#define two_arm_bar_FF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_FF_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = two_arm_bar_FF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) two_arm_bar_FF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_FF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_FF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_FF_acc_row(&acc[l], rw0, t, mpar + 6 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_FF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
      if (sens) {  /* the step and its tangents in one */
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv};
        sens->step(sens->ctx, m0, a, y_new);
      } else {
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FF_cstep_v(a, o);
      }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = two_arm_bar_FF_blame_divergence(s2l, &bad);
          two_arm_bar_FF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef two_arm_bar_FF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of two_arm_bar_FF (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 14 minimal-state values, NR = 4 reference angles,
 * NQ = 7 coordinates, NS = 2 elbow sines, NT = 4 torques, 3 wrench values,
 * NP = 46 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as two_arm_bar_FF_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} two_arm_bar_FF_stepper_t;

CASADI_SYMBOL_EXPORT long long two_arm_bar_FF_stepper_sizes(long long* out)
{
  out[0] = sizeof(two_arm_bar_FF_stepper_t); out[1] = 14; out[2] = 4; out[3] = 7; out[4] = 2;
  out[5] = 4; out[6] = 46; out[7] = 8; out[8] = 31; out[9] = 30;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of two_arm_bar_FF over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what two_arm_bar_FF_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long two_arm_bar_FF_stepper_init_v(two_arm_bar_FF_stepper_t* c)
{
  enum { W = CD_LANES, NY = 14, NR = 4, NQ = 7, NS = 2, NP = 46 };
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
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FF_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = two_arm_bar_FF_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long two_arm_bar_FF_stepper_step_v(two_arm_bar_FF_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 14, NR = 4, NQ = 7, NS = 2, NT = 4, NP = 46,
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
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = two_arm_bar_FF_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; two_arm_bar_FF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = two_arm_bar_FF_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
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

/* As two_arm_bar_FF_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void two_arm_bar_FF_stepper_observe_v(two_arm_bar_FF_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 14, NR = 4, NT = 4, NP = 46, NWP = 8, NROW = 30 };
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
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FF_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of a control law for every running member of a two_arm_bar_FF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (two_arm_bar_FF_fmeas), the path (two_arm_bar_path) and the law's lane kernel law->f_v. lp (law->nlp),
 * sched (NSCH), task_data (ntask) and q0 (NT) are shared; xs (n, NX) holds the law's states, member-major.
 * Outputs, member-major, written for running members only (status 0): law_tau (n, NT), xs_next
 * (n, NX), t_des (n, NL), ee_des (n, NEE), task (n, 9): the law's desired pose, velocity and
 * acceleration (its published targets, else the task's), as the controlled run records them.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void two_arm_bar_FF_law_sample_v(two_arm_bar_FF_stepper_t* c, const cd_law_t* law, long long measure, const casadi_real* lp,
    const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* q0, const casadi_real* xs,
    casadi_real* law_tau, casadi_real* xs_next, casadi_real* t_des, casadi_real* ee_des, casadi_real* task_out)
{
  enum { W = CD_LANES, NY = 14, NQ = 7, NT = 4, NP = 46, NWP = 8, NL = 1,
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
      two_arm_bar_FF_fmeas_v(a, o);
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

CASADI_SYMBOL_EXPORT int two_arm_bar_FF_batch_lanes(void) { return CD_LANES; }
