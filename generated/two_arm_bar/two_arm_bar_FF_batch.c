/* coopdyn generated file: DO NOT EDIT. SIMD batch loops of system 'two_arm_bar', grasps FF.
 * inputs hash c925b8730b936a5c; `make generate` rebuilds it from derive/ and the system file. */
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
  cdv a176, a177, a178, a179, a180;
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
  a27 = arg[3][34];
  a28 = arg[3][36];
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
  a52 = arg[3][31];
  a55 = arg[3][17];
  a56 = arg[0][5];
  a57 = cd_vcos(a56);
  a58 = arg[3][19];
  a59 = a57 * a58;
  a60 = arg[0][6];
  a61 = a56 + a60;
  a62 = cd_vcos(a61);
  a63 = arg[3][20];
  a64 = a62 * a63;
  a65 = a59 + a64;
  a66 = a55 + a65;
  a67 = arg[3][29];
  a68 = a9 * a67;
  a69 = arg[3][30];
  a70 = a12 * a69;
  a68 = a68 - a70;
  a70 = a0 + a68;
  a66 = a66 - a70;
  a66 = a52 * a66;
  a70 = arg[3][32];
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
  a44 = arg[3][18];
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
  a68 = arg[3][35];
  a11 = a11 / a68;
  a12 = a4 * a11;
  a12 = a23 + a12;
  a87 = a12 * a84;
  a87 = a76 - a87;
  a87 = a7 * a87;
  a88 = arg[2][1];
  a19 = cd_vif0(a19, a14);
  a19 = a88 + a19;
  a14 = arg[3][37];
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
  a107 = arg[3][6];
  a112 = arg[3][8];
  a113 = a112 * a112;
  a114 = arg[3][4];
  a115 = a33 * a33;
  a116 = a114 * a115;
  a117 = a113 * a116;
  a117 = a107 + a117;
  a118 = arg[3][9];
  a119 = a118 * a118;
  a116 = a116 * a119;
  a117 = a117 + a116;
  a116 = a47 * a47;
  a120 = a114 * a116;
  a121 = a113 * a120;
  a117 = a117 + a121;
  a120 = a119 * a120;
  a117 = a117 + a120;
  a120 = a34 * a34;
  a120 = a120 * a108;
  a115 = a115 * a120;
  a117 = a117 + a115;
  a116 = a116 * a120;
  a117 = a117 + a116;
  a116 = a108 * a37;
  a115 = a110 * a116;
  a121 = a35 * a115;
  a122 = cd_splat(2.0) * a121;
  a117 = a117 - a122;
  a122 = a38 * a108;
  a123 = a105 * a122;
  a124 = a35 * a123;
  a125 = cd_splat(2.0) * a124;
  a117 = a117 + a125;
  a122 = a110 * a122;
  a125 = a48 * a122;
  a126 = cd_splat(2.0) * a125;
  a117 = a117 + a126;
  a116 = a105 * a116;
  a126 = a48 * a116;
  a127 = cd_splat(2.0) * a126;
  a117 = a117 + a127;
  a117 = a117 + a109;
  a127 = a117 * a109;
  a124 = a124 - a121;
  a124 = a124 + a125;
  a124 = a124 + a126;
  a124 = a124 + a109;
  a126 = a124 * a124;
  a127 = a127 - a126;
  a109 = a109 / a127;
  a126 = arg[1][0];
  a125 = a33 * a118;
  a125 = a125 * a28;
  a125 = a125 * a114;
  a121 = a14 * a114;
  a121 = a112 * a121;
  a33 = a33 * a121;
  a125 = a125 - a33;
  a33 = cd_splat(2.0) * a38;
  a33 = a33 * a105;
  a33 = a33 * a34;
  a33 = a33 * a108;
  a33 = a33 * a47;
  a33 = a33 * a51;
  a33 = a33 * a53;
  a125 = a125 + a33;
  a33 = a38 * a105;
  a33 = a33 * a34;
  a33 = a33 * a108;
  a33 = a33 * a47;
  a128 = a53 * a53;
  a33 = a33 * a128;
  a125 = a125 + a33;
  a33 = a38 * a110;
  a129 = a33 * a28;
  a129 = a129 * a108;
  a125 = a125 + a129;
  a112 = a112 * a28;
  a112 = a112 * a114;
  a129 = a112 * a47;
  a125 = a125 + a129;
  a129 = a118 * a14;
  a129 = a129 * a114;
  a130 = a129 * a47;
  a125 = a125 + a130;
  a130 = a105 * a28;
  a130 = a130 * a108;
  a131 = a130 * a37;
  a125 = a125 + a131;
  a131 = a110 * a14;
  a131 = a131 * a108;
  a132 = a131 * a37;
  a125 = a125 + a132;
  a132 = a28 * a34;
  a132 = a132 * a108;
  a47 = a132 * a47;
  a125 = a125 + a47;
  a47 = a14 * a108;
  a133 = a35 * a47;
  a125 = a125 - a133;
  a133 = a51 * a53;
  a133 = cd_splat(2.0) * a133;
  a134 = a133 * a115;
  a134 = a134 * a48;
  a125 = a125 - a134;
  a134 = a115 * a48;
  a134 = a134 * a128;
  a125 = a125 - a134;
  a128 = a35 * a128;
  a134 = a122 * a128;
  a125 = a125 - a134;
  a133 = a35 * a133;
  a134 = a122 * a133;
  a125 = a125 - a134;
  a128 = a116 * a128;
  a125 = a125 - a128;
  a133 = a116 * a133;
  a125 = a125 - a133;
  a133 = a105 * a47;
  a38 = a38 * a133;
  a125 = a125 - a38;
  a125 = a126 - a125;
  a41 = a41 * a24;
  a50 = a50 * a42;
  a41 = a41 - a50;
  a125 = a125 - a41;
  a109 = a109 * a125;
  a124 = a124 / a127;
  a41 = arg[1][1];
  a50 = a28 * a108;
  a33 = a33 * a50;
  a128 = a105 * a50;
  a134 = a37 * a128;
  a33 = a33 + a134;
  a134 = a110 * a47;
  a37 = a37 * a134;
  a33 = a33 + a37;
  a37 = a51 * a51;
  a48 = a48 * a37;
  a115 = a48 * a115;
  a33 = a33 + a115;
  a48 = a48 * a123;
  a33 = a33 - a48;
  a35 = a35 * a37;
  a122 = a122 * a35;
  a33 = a33 + a122;
  a116 = a116 * a35;
  a33 = a33 + a116;
  a33 = a33 - a38;
  a33 = a41 - a33;
  a40 = a40 * a24;
  a49 = a49 * a42;
  a40 = a40 - a49;
  a33 = a33 - a40;
  a40 = a124 * a33;
  a109 = a109 - a40;
  a40 = a4 * a109;
  a40 = a51 + a40;
  a49 = a103 * a40;
  a117 = a117 / a127;
  a117 = a117 * a33;
  a124 = a124 * a125;
  a117 = a117 - a124;
  a124 = a4 * a117;
  a124 = a53 + a124;
  a125 = a102 * a124;
  a49 = a49 + a125;
  a125 = a79 * a43;
  a33 = a80 * a45;
  a125 = a125 + a33;
  a33 = a12 * a125;
  a33 = a76 - a33;
  a49 = a49 + a33;
  a49 = a46 * a49;
  a99 = a99 - a49;
  a91 = a91 + a99;
  a49 = a4 * a75;
  a49 = a56 + a49;
  a33 = cd_vcos(a49);
  a127 = a33 * a58;
  a42 = a4 * a77;
  a42 = a60 + a42;
  a42 = a49 + a42;
  a24 = cd_vcos(a42);
  a38 = a24 * a63;
  a116 = a127 + a38;
  a35 = a55 + a116;
  a122 = a80 * a67;
  a37 = a79 * a69;
  a122 = a122 - a37;
  a78 = a78 + a122;
  a35 = a35 - a78;
  a35 = a52 * a35;
  a49 = cd_vsin(a49);
  a78 = a58 * a49;
  a42 = cd_vsin(a42);
  a37 = a63 * a42;
  a48 = a78 + a37;
  a123 = arg[3][24];
  a115 = arg[3][27];
  a135 = a115 * a115;
  a136 = a62 * a62;
  a137 = arg[3][22];
  a136 = a136 * a137;
  a138 = a135 * a136;
  a138 = a123 + a138;
  a139 = arg[3][28];
  a140 = a139 * a139;
  a136 = a136 * a140;
  a138 = a138 + a136;
  a136 = a61 * a61;
  a136 = a137 * a136;
  a141 = a135 * a136;
  a138 = a138 + a141;
  a136 = a140 * a136;
  a138 = a138 + a136;
  a136 = arg[3][23];
  a141 = arg[3][25];
  a142 = a141 * a141;
  a143 = arg[3][21];
  a144 = a57 * a57;
  a145 = a143 * a144;
  a146 = a142 * a145;
  a146 = a136 + a146;
  a147 = arg[3][26];
  a148 = a147 * a147;
  a145 = a145 * a148;
  a146 = a146 + a145;
  a145 = a71 * a71;
  a149 = a143 * a145;
  a150 = a142 * a149;
  a146 = a146 + a150;
  a149 = a148 * a149;
  a146 = a146 + a149;
  a149 = a58 * a58;
  a149 = a149 * a137;
  a144 = a144 * a149;
  a146 = a146 + a144;
  a145 = a145 * a149;
  a146 = a146 + a145;
  a145 = a137 * a61;
  a144 = a139 * a145;
  a150 = a59 * a144;
  a151 = cd_splat(2.0) * a150;
  a146 = a146 - a151;
  a151 = a62 * a137;
  a152 = a115 * a151;
  a153 = a59 * a152;
  a154 = cd_splat(2.0) * a153;
  a146 = a146 + a154;
  a151 = a139 * a151;
  a154 = a72 * a151;
  a155 = cd_splat(2.0) * a154;
  a146 = a146 + a155;
  a145 = a115 * a145;
  a155 = a72 * a145;
  a156 = cd_splat(2.0) * a155;
  a146 = a146 + a156;
  a146 = a146 + a138;
  a156 = a146 * a138;
  a153 = a153 - a150;
  a153 = a153 + a154;
  a153 = a153 + a155;
  a153 = a153 + a138;
  a155 = a153 * a153;
  a156 = a156 - a155;
  a138 = a138 / a156;
  a155 = arg[1][2];
  a154 = a57 * a147;
  a154 = a154 * a28;
  a154 = a154 * a143;
  a150 = a14 * a143;
  a150 = a141 * a150;
  a57 = a57 * a150;
  a154 = a154 - a57;
  a57 = cd_splat(2.0) * a62;
  a57 = a57 * a115;
  a57 = a57 * a58;
  a57 = a57 * a137;
  a57 = a57 * a71;
  a57 = a57 * a75;
  a57 = a57 * a77;
  a154 = a154 + a57;
  a57 = a62 * a115;
  a57 = a57 * a58;
  a57 = a57 * a137;
  a57 = a57 * a71;
  a157 = a77 * a77;
  a57 = a57 * a157;
  a154 = a154 + a57;
  a57 = a62 * a139;
  a158 = a57 * a28;
  a158 = a158 * a137;
  a154 = a154 + a158;
  a141 = a141 * a28;
  a141 = a141 * a143;
  a158 = a141 * a71;
  a154 = a154 + a158;
  a158 = a147 * a14;
  a158 = a158 * a143;
  a159 = a158 * a71;
  a154 = a154 + a159;
  a159 = a115 * a28;
  a159 = a159 * a137;
  a160 = a159 * a61;
  a154 = a154 + a160;
  a160 = a139 * a14;
  a160 = a160 * a137;
  a161 = a160 * a61;
  a154 = a154 + a161;
  a161 = a28 * a58;
  a161 = a161 * a137;
  a71 = a161 * a71;
  a154 = a154 + a71;
  a14 = a14 * a137;
  a71 = a59 * a14;
  a154 = a154 - a71;
  a71 = a75 * a77;
  a71 = cd_splat(2.0) * a71;
  a162 = a71 * a144;
  a162 = a162 * a72;
  a154 = a154 - a162;
  a162 = a144 * a72;
  a162 = a162 * a157;
  a154 = a154 - a162;
  a157 = a59 * a157;
  a162 = a151 * a157;
  a154 = a154 - a162;
  a71 = a59 * a71;
  a162 = a151 * a71;
  a154 = a154 - a162;
  a157 = a145 * a157;
  a154 = a154 - a157;
  a71 = a145 * a71;
  a154 = a154 - a71;
  a71 = a115 * a14;
  a62 = a62 * a71;
  a154 = a154 - a62;
  a154 = a155 - a154;
  a65 = a65 * a54;
  a74 = a74 * a66;
  a65 = a65 - a74;
  a154 = a154 - a65;
  a138 = a138 * a154;
  a153 = a153 / a156;
  a65 = arg[1][3];
  a74 = a28 * a137;
  a57 = a57 * a74;
  a157 = a115 * a74;
  a162 = a61 * a157;
  a57 = a57 + a162;
  a162 = a139 * a14;
  a61 = a61 * a162;
  a57 = a57 + a61;
  a61 = a75 * a75;
  a72 = a72 * a61;
  a144 = a72 * a144;
  a57 = a57 + a144;
  a72 = a72 * a152;
  a57 = a57 - a72;
  a59 = a59 * a61;
  a151 = a151 * a59;
  a57 = a57 + a151;
  a145 = a145 * a59;
  a57 = a57 + a145;
  a57 = a57 - a62;
  a57 = a65 - a57;
  a64 = a64 * a54;
  a73 = a73 * a66;
  a64 = a64 - a73;
  a57 = a57 - a64;
  a64 = a153 * a57;
  a138 = a138 - a64;
  a64 = a4 * a138;
  a64 = a75 + a64;
  a73 = a48 * a64;
  a146 = a146 / a156;
  a146 = a146 * a57;
  a153 = a153 * a154;
  a146 = a146 - a153;
  a153 = a4 * a146;
  a153 = a77 + a153;
  a154 = a37 * a153;
  a73 = a73 + a154;
  a79 = a79 * a67;
  a80 = a80 * a69;
  a79 = a79 + a80;
  a80 = a12 * a79;
  a80 = a76 - a80;
  a73 = a73 + a80;
  a73 = a70 * a73;
  a35 = a35 - a73;
  a91 = a91 + a35;
  a91 = a91 / a27;
  a73 = a4 * a91;
  a73 = a3 + a73;
  a80 = cd_splat(2.0) * a73;
  a9 = a9 + a80;
  a76 = a4 * a76;
  a76 = a0 + a76;
  a80 = a4 * a12;
  a80 = a8 + a80;
  a154 = cd_vcos(a80);
  a57 = a154 * a10;
  a80 = cd_vsin(a80);
  a156 = a80 * a13;
  a57 = a57 - a156;
  a156 = a76 + a57;
  a156 = a156 - a15;
  a156 = a7 * a156;
  a66 = a4 * a90;
  a66 = a17 + a66;
  a54 = a80 * a10;
  a62 = a154 * a13;
  a54 = a54 + a62;
  a62 = a66 + a54;
  a62 = a62 - a20;
  a62 = a16 * a62;
  a156 = a156 + a62;
  a62 = -a156;
  a62 = cd_b2d(a6 < a62);
  a156 = a21 * a156;
  a82 = a82 * a16;
  a81 = a81 * a82;
  a81 = cd_vif0(a85, a81);
  a84 = a84 * a87;
  a84 = cd_vif0(a85, a84);
  a81 = a81 - a84;
  a81 = a86 + a81;
  a84 = a18 + a103;
  a87 = a83 + a125;
  a84 = a84 - a87;
  a84 = a30 * a84;
  a87 = a98 * a40;
  a145 = a97 * a124;
  a87 = a87 + a145;
  a145 = a12 * a100;
  a145 = a90 + a145;
  a87 = a87 - a145;
  a87 = a46 * a87;
  a84 = a84 + a87;
  a100 = a100 * a84;
  a125 = a125 * a99;
  a100 = a100 - a125;
  a81 = a81 + a100;
  a100 = a44 + a48;
  a83 = a83 + a79;
  a100 = a100 - a83;
  a100 = a52 * a100;
  a83 = a116 * a64;
  a125 = a38 * a153;
  a83 = a83 + a125;
  a125 = a12 * a122;
  a125 = a90 + a125;
  a83 = a83 - a125;
  a83 = a70 * a83;
  a100 = a100 + a83;
  a122 = a122 * a100;
  a79 = a79 * a35;
  a122 = a122 - a79;
  a81 = a81 + a122;
  a81 = a81 / a68;
  a122 = a4 * a81;
  a122 = a23 + a122;
  a79 = a122 * a54;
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
  a83 = a122 * a57;
  a83 = a82 + a83;
  a83 = a16 * a83;
  a79 = a79 + a83;
  a79 = a22 * a79;
  a156 = a156 + a79;
  a156 = -a156;
  a156 = cd_vfmax(a6, a156);
  a79 = a156 * a7;
  a83 = cd_vif0(a62, a79);
  a83 = a5 + a83;
  a83 = a83 + a29;
  a125 = a4 * a40;
  a125 = a32 + a125;
  a87 = cd_vcos(a125);
  a145 = a87 * a34;
  a59 = a4 * a124;
  a59 = a36 + a59;
  a59 = a125 + a59;
  a151 = cd_vcos(a59);
  a61 = a151 * a39;
  a72 = a145 + a61;
  a152 = a31 + a72;
  a144 = a154 * a43;
  a163 = a80 * a45;
  a144 = a144 - a163;
  a163 = a76 + a144;
  a152 = a152 - a163;
  a152 = a30 * a152;
  a125 = cd_vsin(a125);
  a163 = a34 * a125;
  a59 = cd_vsin(a59);
  a164 = a39 * a59;
  a165 = a163 + a164;
  a166 = a96 * a96;
  a166 = a166 * a108;
  a167 = a106 * a166;
  a167 = a104 + a167;
  a166 = a166 * a111;
  a167 = a167 + a166;
  a166 = a95 * a95;
  a166 = a108 * a166;
  a168 = a106 * a166;
  a167 = a167 + a168;
  a166 = a111 * a166;
  a167 = a167 + a166;
  a166 = a93 * a93;
  a168 = a114 * a166;
  a169 = a113 * a168;
  a169 = a107 + a169;
  a168 = a168 * a119;
  a169 = a169 + a168;
  a168 = a92 * a92;
  a170 = a114 * a168;
  a171 = a113 * a170;
  a169 = a169 + a171;
  a170 = a119 * a170;
  a169 = a169 + a170;
  a166 = a166 * a120;
  a169 = a169 + a166;
  a168 = a168 * a120;
  a169 = a169 + a168;
  a168 = a108 * a95;
  a166 = a110 * a168;
  a170 = a94 * a166;
  a171 = cd_splat(2.0) * a170;
  a169 = a169 - a171;
  a171 = a96 * a108;
  a172 = a105 * a171;
  a173 = a94 * a172;
  a174 = cd_splat(2.0) * a173;
  a169 = a169 + a174;
  a171 = a110 * a171;
  a174 = a101 * a171;
  a175 = cd_splat(2.0) * a174;
  a169 = a169 + a175;
  a168 = a105 * a168;
  a175 = a101 * a168;
  a176 = cd_splat(2.0) * a175;
  a169 = a169 + a176;
  a169 = a169 + a167;
  a176 = a169 * a167;
  a173 = a173 - a170;
  a173 = a173 + a174;
  a173 = a173 + a175;
  a173 = a173 + a167;
  a175 = a173 * a173;
  a176 = a176 - a175;
  a167 = a167 / a176;
  a175 = a93 * a118;
  a175 = a175 * a28;
  a175 = a175 * a114;
  a93 = a93 * a121;
  a175 = a175 - a93;
  a93 = cd_splat(2.0) * a96;
  a93 = a93 * a105;
  a93 = a93 * a34;
  a93 = a93 * a108;
  a93 = a93 * a92;
  a93 = a93 * a40;
  a93 = a93 * a124;
  a175 = a175 + a93;
  a93 = a96 * a105;
  a93 = a93 * a34;
  a93 = a93 * a108;
  a93 = a93 * a92;
  a174 = a124 * a124;
  a93 = a93 * a174;
  a175 = a175 + a93;
  a93 = a96 * a110;
  a170 = a93 * a28;
  a170 = a170 * a108;
  a175 = a175 + a170;
  a170 = a112 * a92;
  a175 = a175 + a170;
  a170 = a129 * a92;
  a175 = a175 + a170;
  a170 = a130 * a95;
  a175 = a175 + a170;
  a170 = a131 * a95;
  a175 = a175 + a170;
  a92 = a132 * a92;
  a175 = a175 + a92;
  a92 = a94 * a47;
  a175 = a175 - a92;
  a92 = a40 * a124;
  a92 = cd_splat(2.0) * a92;
  a170 = a92 * a166;
  a170 = a170 * a101;
  a175 = a175 - a170;
  a170 = a166 * a101;
  a170 = a170 * a174;
  a175 = a175 - a170;
  a174 = a94 * a174;
  a170 = a171 * a174;
  a175 = a175 - a170;
  a92 = a94 * a92;
  a170 = a171 * a92;
  a175 = a175 - a170;
  a174 = a168 * a174;
  a175 = a175 - a174;
  a92 = a168 * a92;
  a175 = a175 - a92;
  a96 = a96 * a133;
  a175 = a175 - a96;
  a175 = a126 - a175;
  a98 = a98 * a84;
  a103 = a103 * a99;
  a98 = a98 - a103;
  a175 = a175 - a98;
  a167 = a167 * a175;
  a173 = a173 / a176;
  a93 = a93 * a50;
  a98 = a95 * a128;
  a93 = a93 + a98;
  a95 = a95 * a134;
  a93 = a93 + a95;
  a95 = a40 * a40;
  a101 = a101 * a95;
  a166 = a101 * a166;
  a93 = a93 + a166;
  a101 = a101 * a172;
  a93 = a93 - a101;
  a94 = a94 * a95;
  a171 = a171 * a94;
  a93 = a93 + a171;
  a168 = a168 * a94;
  a93 = a93 + a168;
  a93 = a93 - a96;
  a93 = a41 - a93;
  a97 = a97 * a84;
  a102 = a102 * a99;
  a97 = a97 - a102;
  a93 = a93 - a97;
  a97 = a173 * a93;
  a167 = a167 - a97;
  a97 = a4 * a167;
  a97 = a51 + a97;
  a102 = a165 * a97;
  a169 = a169 / a176;
  a169 = a169 * a93;
  a173 = a173 * a175;
  a169 = a169 - a173;
  a173 = a4 * a169;
  a173 = a53 + a173;
  a175 = a164 * a173;
  a102 = a102 + a175;
  a175 = a80 * a43;
  a93 = a154 * a45;
  a175 = a175 + a93;
  a93 = a122 * a175;
  a93 = a73 - a93;
  a102 = a102 + a93;
  a102 = a46 * a102;
  a152 = a152 - a102;
  a83 = a83 + a152;
  a102 = a4 * a64;
  a102 = a56 + a102;
  a93 = cd_vcos(a102);
  a176 = a93 * a58;
  a99 = a4 * a153;
  a99 = a60 + a99;
  a99 = a102 + a99;
  a84 = cd_vcos(a99);
  a96 = a84 * a63;
  a168 = a176 + a96;
  a94 = a55 + a168;
  a171 = a154 * a67;
  a95 = a80 * a69;
  a171 = a171 - a95;
  a76 = a76 + a171;
  a94 = a94 - a76;
  a94 = a52 * a94;
  a102 = cd_vsin(a102);
  a76 = a58 * a102;
  a99 = cd_vsin(a99);
  a95 = a63 * a99;
  a101 = a76 + a95;
  a172 = a24 * a24;
  a172 = a172 * a137;
  a166 = a135 * a172;
  a166 = a123 + a166;
  a172 = a172 * a140;
  a166 = a166 + a172;
  a172 = a42 * a42;
  a172 = a137 * a172;
  a98 = a135 * a172;
  a166 = a166 + a98;
  a172 = a140 * a172;
  a166 = a166 + a172;
  a172 = a33 * a33;
  a98 = a143 * a172;
  a103 = a142 * a98;
  a103 = a136 + a103;
  a98 = a98 * a148;
  a103 = a103 + a98;
  a98 = a49 * a49;
  a92 = a143 * a98;
  a174 = a142 * a92;
  a103 = a103 + a174;
  a92 = a148 * a92;
  a103 = a103 + a92;
  a172 = a172 * a149;
  a103 = a103 + a172;
  a98 = a98 * a149;
  a103 = a103 + a98;
  a98 = a137 * a42;
  a172 = a139 * a98;
  a92 = a127 * a172;
  a174 = cd_splat(2.0) * a92;
  a103 = a103 - a174;
  a174 = a24 * a137;
  a170 = a115 * a174;
  a177 = a127 * a170;
  a178 = cd_splat(2.0) * a177;
  a103 = a103 + a178;
  a174 = a139 * a174;
  a178 = a78 * a174;
  a179 = cd_splat(2.0) * a178;
  a103 = a103 + a179;
  a98 = a115 * a98;
  a179 = a78 * a98;
  a180 = cd_splat(2.0) * a179;
  a103 = a103 + a180;
  a103 = a103 + a166;
  a180 = a103 * a166;
  a177 = a177 - a92;
  a177 = a177 + a178;
  a177 = a177 + a179;
  a177 = a177 + a166;
  a179 = a177 * a177;
  a180 = a180 - a179;
  a166 = a166 / a180;
  a179 = a33 * a147;
  a179 = a179 * a28;
  a179 = a179 * a143;
  a33 = a33 * a150;
  a179 = a179 - a33;
  a33 = cd_splat(2.0) * a24;
  a33 = a33 * a115;
  a33 = a33 * a58;
  a33 = a33 * a137;
  a33 = a33 * a49;
  a33 = a33 * a64;
  a33 = a33 * a153;
  a179 = a179 + a33;
  a33 = a24 * a115;
  a33 = a33 * a58;
  a33 = a33 * a137;
  a33 = a33 * a49;
  a178 = a153 * a153;
  a33 = a33 * a178;
  a179 = a179 + a33;
  a33 = a24 * a139;
  a92 = a33 * a28;
  a92 = a92 * a137;
  a179 = a179 + a92;
  a92 = a141 * a49;
  a179 = a179 + a92;
  a92 = a158 * a49;
  a179 = a179 + a92;
  a92 = a159 * a42;
  a179 = a179 + a92;
  a92 = a160 * a42;
  a179 = a179 + a92;
  a49 = a161 * a49;
  a179 = a179 + a49;
  a49 = a127 * a14;
  a179 = a179 - a49;
  a49 = a64 * a153;
  a49 = cd_splat(2.0) * a49;
  a92 = a49 * a172;
  a92 = a92 * a78;
  a179 = a179 - a92;
  a92 = a172 * a78;
  a92 = a92 * a178;
  a179 = a179 - a92;
  a178 = a127 * a178;
  a92 = a174 * a178;
  a179 = a179 - a92;
  a49 = a127 * a49;
  a92 = a174 * a49;
  a179 = a179 - a92;
  a178 = a98 * a178;
  a179 = a179 - a178;
  a49 = a98 * a49;
  a179 = a179 - a49;
  a24 = a24 * a71;
  a179 = a179 - a24;
  a179 = a155 - a179;
  a116 = a116 * a100;
  a48 = a48 * a35;
  a116 = a116 - a48;
  a179 = a179 - a116;
  a166 = a166 * a179;
  a177 = a177 / a180;
  a33 = a33 * a74;
  a116 = a42 * a157;
  a33 = a33 + a116;
  a42 = a42 * a162;
  a33 = a33 + a42;
  a42 = a64 * a64;
  a78 = a78 * a42;
  a172 = a78 * a172;
  a33 = a33 + a172;
  a78 = a78 * a170;
  a33 = a33 - a78;
  a127 = a127 * a42;
  a174 = a174 * a127;
  a33 = a33 + a174;
  a98 = a98 * a127;
  a33 = a33 + a98;
  a33 = a33 - a24;
  a33 = a65 - a33;
  a38 = a38 * a100;
  a37 = a37 * a35;
  a38 = a38 - a37;
  a33 = a33 - a38;
  a38 = a177 * a33;
  a166 = a166 - a38;
  a38 = a4 * a166;
  a38 = a75 + a38;
  a37 = a101 * a38;
  a103 = a103 / a180;
  a103 = a103 * a33;
  a177 = a177 * a179;
  a103 = a103 - a177;
  a4 = a4 * a103;
  a4 = a77 + a4;
  a177 = a95 * a4;
  a37 = a37 + a177;
  a80 = a80 * a67;
  a154 = a154 * a69;
  a80 = a80 + a154;
  a154 = a122 * a80;
  a154 = a73 - a154;
  a37 = a37 + a154;
  a37 = a70 * a37;
  a94 = a94 - a37;
  a83 = a83 + a94;
  a83 = a83 / a27;
  a37 = a1 * a83;
  a37 = a3 + a37;
  a9 = a9 + a37;
  a9 = a2 * a9;
  a9 = a0 + a9;
  res[0][0] = a9;
  a90 = cd_splat(2.0) * a90;
  a90 = a25 + a90;
  a9 = cd_splat(2.0) * a82;
  a90 = a90 + a9;
  a156 = a156 * a16;
  a9 = cd_vif0(a62, a156);
  a9 = a88 + a9;
  a9 = a9 + a89;
  a154 = a18 + a165;
  a177 = a66 + a175;
  a154 = a154 - a177;
  a154 = a30 * a154;
  a177 = a72 * a97;
  a179 = a61 * a173;
  a177 = a177 + a179;
  a179 = a122 * a144;
  a179 = a82 + a179;
  a177 = a177 - a179;
  a177 = a46 * a177;
  a154 = a154 + a177;
  a9 = a9 + a154;
  a177 = a44 + a101;
  a66 = a66 + a80;
  a177 = a177 - a66;
  a177 = a52 * a177;
  a66 = a168 * a38;
  a179 = a96 * a4;
  a66 = a66 + a179;
  a179 = a122 * a171;
  a179 = a82 + a179;
  a66 = a66 - a179;
  a66 = a70 * a66;
  a177 = a177 + a66;
  a9 = a9 + a177;
  a9 = a9 / a27;
  a66 = a1 * a9;
  a66 = a25 + a66;
  a90 = a90 + a66;
  a90 = a2 * a90;
  a90 = a17 + a90;
  res[0][1] = a90;
  a12 = cd_splat(2.0) * a12;
  a12 = a23 + a12;
  a90 = cd_splat(2.0) * a122;
  a12 = a12 + a90;
  a57 = a57 * a156;
  a57 = cd_vif0(a62, a57);
  a54 = a54 * a79;
  a62 = cd_vif0(a62, a54);
  a57 = a57 - a62;
  a57 = a86 + a57;
  a144 = a144 * a154;
  a175 = a175 * a152;
  a144 = a144 - a175;
  a57 = a57 + a144;
  a171 = a171 * a177;
  a80 = a80 * a94;
  a171 = a171 - a80;
  a57 = a57 + a171;
  a57 = a57 / a68;
  a171 = a1 * a57;
  a171 = a23 + a171;
  a12 = a12 + a171;
  a12 = a2 * a12;
  a12 = a8 + a12;
  res[0][2] = a12;
  a40 = cd_splat(2.0) * a40;
  a40 = a51 + a40;
  a12 = cd_splat(2.0) * a97;
  a40 = a40 + a12;
  a12 = a151 * a151;
  a12 = a12 * a108;
  a80 = a106 * a12;
  a80 = a104 + a80;
  a12 = a12 * a111;
  a80 = a80 + a12;
  a12 = a59 * a59;
  a12 = a108 * a12;
  a144 = a106 * a12;
  a80 = a80 + a144;
  a12 = a111 * a12;
  a80 = a80 + a12;
  a12 = a87 * a87;
  a144 = a114 * a12;
  a175 = a113 * a144;
  a175 = a107 + a175;
  a144 = a144 * a119;
  a175 = a175 + a144;
  a144 = a125 * a125;
  a62 = a114 * a144;
  a54 = a113 * a62;
  a175 = a175 + a54;
  a62 = a119 * a62;
  a175 = a175 + a62;
  a12 = a12 * a120;
  a175 = a175 + a12;
  a144 = a144 * a120;
  a175 = a175 + a144;
  a144 = a108 * a59;
  a12 = a110 * a144;
  a62 = a145 * a12;
  a54 = cd_splat(2.0) * a62;
  a175 = a175 - a54;
  a54 = a151 * a108;
  a79 = a105 * a54;
  a156 = a145 * a79;
  a90 = cd_splat(2.0) * a156;
  a175 = a175 + a90;
  a54 = a110 * a54;
  a90 = a163 * a54;
  a179 = cd_splat(2.0) * a90;
  a175 = a175 + a179;
  a144 = a105 * a144;
  a179 = a163 * a144;
  a33 = cd_splat(2.0) * a179;
  a175 = a175 + a33;
  a175 = a175 + a80;
  a33 = a175 * a80;
  a156 = a156 - a62;
  a156 = a156 + a90;
  a156 = a156 + a179;
  a156 = a156 + a80;
  a179 = a156 * a156;
  a33 = a33 - a179;
  a80 = a80 / a33;
  a179 = a87 * a118;
  a179 = a179 * a28;
  a179 = a179 * a114;
  a87 = a87 * a121;
  a179 = a179 - a87;
  a87 = cd_splat(2.0) * a151;
  a87 = a87 * a105;
  a87 = a87 * a34;
  a87 = a87 * a108;
  a87 = a87 * a125;
  a87 = a87 * a97;
  a87 = a87 * a173;
  a179 = a179 + a87;
  a87 = a151 * a105;
  a87 = a87 * a34;
  a87 = a87 * a108;
  a87 = a87 * a125;
  a90 = a173 * a173;
  a87 = a87 * a90;
  a179 = a179 + a87;
  a87 = a151 * a110;
  a62 = a87 * a28;
  a62 = a62 * a108;
  a179 = a179 + a62;
  a62 = a112 * a125;
  a179 = a179 + a62;
  a62 = a129 * a125;
  a179 = a179 + a62;
  a62 = a130 * a59;
  a179 = a179 + a62;
  a62 = a131 * a59;
  a179 = a179 + a62;
  a125 = a132 * a125;
  a179 = a179 + a125;
  a125 = a145 * a47;
  a179 = a179 - a125;
  a125 = a97 * a173;
  a125 = cd_splat(2.0) * a125;
  a62 = a125 * a12;
  a62 = a62 * a163;
  a179 = a179 - a62;
  a62 = a12 * a163;
  a62 = a62 * a90;
  a179 = a179 - a62;
  a90 = a145 * a90;
  a62 = a54 * a90;
  a179 = a179 - a62;
  a125 = a145 * a125;
  a62 = a54 * a125;
  a179 = a179 - a62;
  a90 = a144 * a90;
  a179 = a179 - a90;
  a125 = a144 * a125;
  a179 = a179 - a125;
  a151 = a151 * a133;
  a179 = a179 - a151;
  a179 = a126 - a179;
  a72 = a72 * a154;
  a165 = a165 * a152;
  a72 = a72 - a165;
  a179 = a179 - a72;
  a80 = a80 * a179;
  a156 = a156 / a33;
  a87 = a87 * a50;
  a72 = a59 * a128;
  a87 = a87 + a72;
  a59 = a59 * a134;
  a87 = a87 + a59;
  a59 = a97 * a97;
  a163 = a163 * a59;
  a12 = a163 * a12;
  a87 = a87 + a12;
  a163 = a163 * a79;
  a87 = a87 - a163;
  a145 = a145 * a59;
  a54 = a54 * a145;
  a87 = a87 + a54;
  a144 = a144 * a145;
  a87 = a87 + a144;
  a87 = a87 - a151;
  a87 = a41 - a87;
  a61 = a61 * a154;
  a164 = a164 * a152;
  a61 = a61 - a164;
  a87 = a87 - a61;
  a61 = a156 * a87;
  a80 = a80 - a61;
  a61 = a1 * a80;
  a61 = a51 + a61;
  a40 = a40 + a61;
  a40 = a2 * a40;
  a40 = a32 + a40;
  res[0][3] = a40;
  a124 = cd_splat(2.0) * a124;
  a124 = a53 + a124;
  a40 = cd_splat(2.0) * a173;
  a124 = a124 + a40;
  a175 = a175 / a33;
  a175 = a175 * a87;
  a156 = a156 * a179;
  a175 = a175 - a156;
  a156 = a1 * a175;
  a156 = a53 + a156;
  a124 = a124 + a156;
  a124 = a2 * a124;
  a124 = a36 + a124;
  res[0][4] = a124;
  a64 = cd_splat(2.0) * a64;
  a64 = a75 + a64;
  a124 = cd_splat(2.0) * a38;
  a64 = a64 + a124;
  a124 = a84 * a84;
  a124 = a124 * a137;
  a179 = a135 * a124;
  a179 = a123 + a179;
  a124 = a124 * a140;
  a179 = a179 + a124;
  a124 = a99 * a99;
  a124 = a137 * a124;
  a87 = a135 * a124;
  a179 = a179 + a87;
  a124 = a140 * a124;
  a179 = a179 + a124;
  a124 = a93 * a93;
  a87 = a143 * a124;
  a33 = a142 * a87;
  a33 = a136 + a33;
  a87 = a87 * a148;
  a33 = a33 + a87;
  a87 = a102 * a102;
  a40 = a143 * a87;
  a164 = a142 * a40;
  a33 = a33 + a164;
  a40 = a148 * a40;
  a33 = a33 + a40;
  a124 = a124 * a149;
  a33 = a33 + a124;
  a87 = a87 * a149;
  a33 = a33 + a87;
  a87 = a137 * a99;
  a124 = a139 * a87;
  a40 = a176 * a124;
  a164 = cd_splat(2.0) * a40;
  a33 = a33 - a164;
  a164 = a84 * a137;
  a152 = a115 * a164;
  a154 = a176 * a152;
  a151 = cd_splat(2.0) * a154;
  a33 = a33 + a151;
  a164 = a139 * a164;
  a151 = a76 * a164;
  a144 = cd_splat(2.0) * a151;
  a33 = a33 + a144;
  a87 = a115 * a87;
  a144 = a76 * a87;
  a145 = cd_splat(2.0) * a144;
  a33 = a33 + a145;
  a33 = a33 + a179;
  a145 = a33 * a179;
  a154 = a154 - a40;
  a154 = a154 + a151;
  a154 = a154 + a144;
  a154 = a154 + a179;
  a144 = a154 * a154;
  a145 = a145 - a144;
  a179 = a179 / a145;
  a144 = a93 * a147;
  a144 = a144 * a28;
  a144 = a144 * a143;
  a93 = a93 * a150;
  a144 = a144 - a93;
  a93 = cd_splat(2.0) * a84;
  a93 = a93 * a115;
  a93 = a93 * a58;
  a93 = a93 * a137;
  a93 = a93 * a102;
  a93 = a93 * a38;
  a93 = a93 * a4;
  a144 = a144 + a93;
  a93 = a84 * a115;
  a93 = a93 * a58;
  a93 = a93 * a137;
  a93 = a93 * a102;
  a151 = a4 * a4;
  a93 = a93 * a151;
  a144 = a144 + a93;
  a93 = a84 * a139;
  a40 = a93 * a28;
  a40 = a40 * a137;
  a144 = a144 + a40;
  a40 = a141 * a102;
  a144 = a144 + a40;
  a40 = a158 * a102;
  a144 = a144 + a40;
  a40 = a159 * a99;
  a144 = a144 + a40;
  a40 = a160 * a99;
  a144 = a144 + a40;
  a102 = a161 * a102;
  a144 = a144 + a102;
  a102 = a176 * a14;
  a144 = a144 - a102;
  a102 = a38 * a4;
  a102 = cd_splat(2.0) * a102;
  a40 = a102 * a124;
  a40 = a40 * a76;
  a144 = a144 - a40;
  a40 = a124 * a76;
  a40 = a40 * a151;
  a144 = a144 - a40;
  a151 = a176 * a151;
  a40 = a164 * a151;
  a144 = a144 - a40;
  a102 = a176 * a102;
  a40 = a164 * a102;
  a144 = a144 - a40;
  a151 = a87 * a151;
  a144 = a144 - a151;
  a102 = a87 * a102;
  a144 = a144 - a102;
  a84 = a84 * a71;
  a144 = a144 - a84;
  a144 = a155 - a144;
  a168 = a168 * a177;
  a101 = a101 * a94;
  a168 = a168 - a101;
  a144 = a144 - a168;
  a179 = a179 * a144;
  a154 = a154 / a145;
  a93 = a93 * a74;
  a168 = a99 * a157;
  a93 = a93 + a168;
  a99 = a99 * a162;
  a93 = a93 + a99;
  a99 = a38 * a38;
  a76 = a76 * a99;
  a124 = a76 * a124;
  a93 = a93 + a124;
  a76 = a76 * a152;
  a93 = a93 - a76;
  a176 = a176 * a99;
  a164 = a164 * a176;
  a93 = a93 + a164;
  a87 = a87 * a176;
  a93 = a93 + a87;
  a93 = a93 - a84;
  a93 = a65 - a93;
  a96 = a96 * a177;
  a95 = a95 * a94;
  a96 = a96 - a95;
  a93 = a93 - a96;
  a96 = a154 * a93;
  a179 = a179 - a96;
  a96 = a1 * a179;
  a96 = a75 + a96;
  a64 = a64 + a96;
  a64 = a2 * a64;
  a64 = a56 + a64;
  res[0][5] = a64;
  a153 = cd_splat(2.0) * a153;
  a153 = a77 + a153;
  a64 = cd_splat(2.0) * a4;
  a153 = a153 + a64;
  a33 = a33 / a145;
  a33 = a33 * a93;
  a154 = a154 * a144;
  a33 = a33 - a154;
  a154 = a1 * a33;
  a154 = a77 + a154;
  a153 = a153 + a154;
  a153 = a2 * a153;
  a153 = a60 + a153;
  res[0][6] = a153;
  a91 = cd_splat(2.0) * a91;
  a26 = a26 + a91;
  a83 = cd_splat(2.0) * a83;
  a26 = a26 + a83;
  a73 = a1 * a73;
  a0 = a0 + a73;
  a122 = a1 * a122;
  a8 = a8 + a122;
  a122 = cd_vcos(a8);
  a73 = a122 * a10;
  a8 = cd_vsin(a8);
  a83 = a8 * a13;
  a73 = a73 - a83;
  a83 = a0 + a73;
  a83 = a83 - a15;
  a83 = a7 * a83;
  a82 = a1 * a82;
  a17 = a17 + a82;
  a10 = a8 * a10;
  a13 = a122 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a83 = a83 + a13;
  a13 = -a83;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a83;
  a83 = a171 * a10;
  a83 = a37 - a83;
  a83 = a7 * a83;
  a20 = a171 * a73;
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
  a173 = a1 * a173;
  a36 = a36 + a173;
  a36 = a32 + a36;
  a173 = cd_vcos(a36);
  a21 = a173 * a39;
  a22 = a29 + a21;
  a31 = a31 + a22;
  a83 = a122 * a43;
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
  a15 = a82 * a61;
  a91 = a39 * a156;
  a15 = a15 + a91;
  a43 = a8 * a43;
  a45 = a122 * a45;
  a43 = a43 + a45;
  a45 = a171 * a43;
  a45 = a37 - a45;
  a15 = a15 + a45;
  a15 = a46 * a15;
  a31 = a31 - a15;
  a5 = a5 + a31;
  a38 = a1 * a38;
  a56 = a56 + a38;
  a38 = cd_vcos(a56);
  a15 = a38 * a58;
  a1 = a1 * a4;
  a60 = a60 + a1;
  a60 = a56 + a60;
  a1 = cd_vcos(a60);
  a4 = a1 * a63;
  a45 = a15 + a4;
  a55 = a55 + a45;
  a91 = a122 * a67;
  a153 = a8 * a69;
  a91 = a91 - a153;
  a0 = a0 + a91;
  a55 = a55 - a0;
  a55 = a52 * a55;
  a56 = cd_vsin(a56);
  a0 = a58 * a56;
  a60 = cd_vsin(a60);
  a63 = a63 * a60;
  a153 = a0 + a63;
  a144 = a153 * a96;
  a93 = a63 * a154;
  a144 = a144 + a93;
  a8 = a8 * a67;
  a122 = a122 * a69;
  a8 = a8 + a122;
  a122 = a171 * a8;
  a37 = a37 - a122;
  a144 = a144 + a37;
  a144 = a70 * a144;
  a55 = a55 - a144;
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
  a18 = a22 * a61;
  a89 = a21 * a156;
  a18 = a18 + a89;
  a89 = a171 * a83;
  a89 = a66 + a89;
  a18 = a18 - a89;
  a46 = a46 * a18;
  a30 = a30 + a46;
  a88 = a88 + a30;
  a44 = a44 + a153;
  a17 = a17 + a8;
  a44 = a44 - a17;
  a52 = a52 * a44;
  a44 = a45 * a96;
  a17 = a4 * a154;
  a44 = a44 + a17;
  a171 = a171 * a91;
  a66 = a66 + a171;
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
  a167 = cd_splat(2.0) * a167;
  a109 = a109 + a167;
  a80 = cd_splat(2.0) * a80;
  a109 = a109 + a80;
  a80 = a173 * a173;
  a80 = a80 * a108;
  a167 = a106 * a80;
  a104 = a104 + a167;
  a80 = a80 * a111;
  a104 = a104 + a80;
  a80 = a36 * a36;
  a80 = a108 * a80;
  a106 = a106 * a80;
  a104 = a104 + a106;
  a111 = a111 * a80;
  a104 = a104 + a111;
  a111 = a97 * a97;
  a80 = a114 * a111;
  a106 = a113 * a80;
  a107 = a107 + a106;
  a80 = a80 * a119;
  a107 = a107 + a80;
  a80 = a32 * a32;
  a106 = a114 * a80;
  a113 = a113 * a106;
  a107 = a107 + a113;
  a119 = a119 * a106;
  a107 = a107 + a119;
  a111 = a111 * a120;
  a107 = a107 + a111;
  a80 = a80 * a120;
  a107 = a107 + a80;
  a80 = a108 * a36;
  a120 = a110 * a80;
  a111 = a29 * a120;
  a119 = cd_splat(2.0) * a111;
  a107 = a107 - a119;
  a119 = a173 * a108;
  a106 = a105 * a119;
  a113 = a29 * a106;
  a167 = cd_splat(2.0) * a113;
  a107 = a107 + a167;
  a119 = a110 * a119;
  a167 = a20 * a119;
  a23 = cd_splat(2.0) * a167;
  a107 = a107 + a23;
  a80 = a105 * a80;
  a23 = a20 * a80;
  a11 = cd_splat(2.0) * a23;
  a107 = a107 + a11;
  a107 = a107 + a104;
  a11 = a107 * a104;
  a113 = a113 - a111;
  a113 = a113 + a167;
  a113 = a113 + a23;
  a113 = a113 + a104;
  a23 = a113 * a113;
  a11 = a11 - a23;
  a104 = a104 / a11;
  a118 = a97 * a118;
  a118 = a118 * a28;
  a118 = a118 * a114;
  a97 = a97 * a121;
  a118 = a118 - a97;
  a97 = cd_splat(2.0) * a173;
  a97 = a97 * a105;
  a97 = a97 * a34;
  a97 = a97 * a108;
  a97 = a97 * a32;
  a97 = a97 * a61;
  a97 = a97 * a156;
  a118 = a118 + a97;
  a105 = a173 * a105;
  a105 = a105 * a34;
  a105 = a105 * a108;
  a105 = a105 * a32;
  a34 = a156 * a156;
  a105 = a105 * a34;
  a118 = a118 + a105;
  a110 = a173 * a110;
  a105 = a110 * a28;
  a105 = a105 * a108;
  a118 = a118 + a105;
  a112 = a112 * a32;
  a118 = a118 + a112;
  a129 = a129 * a32;
  a118 = a118 + a129;
  a130 = a130 * a36;
  a118 = a118 + a130;
  a131 = a131 * a36;
  a118 = a118 + a131;
  a132 = a132 * a32;
  a118 = a118 + a132;
  a47 = a29 * a47;
  a118 = a118 - a47;
  a156 = a61 * a156;
  a156 = cd_splat(2.0) * a156;
  a47 = a156 * a120;
  a47 = a47 * a20;
  a118 = a118 - a47;
  a47 = a120 * a20;
  a47 = a47 * a34;
  a118 = a118 - a47;
  a34 = a29 * a34;
  a47 = a119 * a34;
  a118 = a118 - a47;
  a156 = a29 * a156;
  a47 = a119 * a156;
  a118 = a118 - a47;
  a34 = a80 * a34;
  a118 = a118 - a34;
  a156 = a80 * a156;
  a118 = a118 - a156;
  a173 = a173 * a133;
  a118 = a118 - a173;
  a126 = a126 - a118;
  a22 = a22 * a30;
  a82 = a82 * a31;
  a22 = a22 - a82;
  a126 = a126 - a22;
  a104 = a104 * a126;
  a113 = a113 / a11;
  a110 = a110 * a50;
  a128 = a36 * a128;
  a110 = a110 + a128;
  a36 = a36 * a134;
  a110 = a110 + a36;
  a61 = a61 * a61;
  a20 = a20 * a61;
  a120 = a20 * a120;
  a110 = a110 + a120;
  a20 = a20 * a106;
  a110 = a110 - a20;
  a29 = a29 * a61;
  a119 = a119 * a29;
  a110 = a110 + a119;
  a80 = a80 * a29;
  a110 = a110 + a80;
  a110 = a110 - a173;
  a41 = a41 - a110;
  a21 = a21 * a30;
  a39 = a39 * a31;
  a21 = a21 - a39;
  a41 = a41 - a21;
  a21 = a113 * a41;
  a104 = a104 - a21;
  a109 = a109 + a104;
  a109 = a2 * a109;
  a51 = a51 + a109;
  res[0][10] = a51;
  a169 = cd_splat(2.0) * a169;
  a117 = a117 + a169;
  a175 = cd_splat(2.0) * a175;
  a117 = a117 + a175;
  a107 = a107 / a11;
  a107 = a107 * a41;
  a113 = a113 * a126;
  a107 = a107 - a113;
  a117 = a117 + a107;
  a117 = a2 * a117;
  a53 = a53 + a117;
  res[0][11] = a53;
  a166 = cd_splat(2.0) * a166;
  a138 = a138 + a166;
  a179 = cd_splat(2.0) * a179;
  a138 = a138 + a179;
  a179 = a1 * a1;
  a179 = a179 * a137;
  a166 = a135 * a179;
  a123 = a123 + a166;
  a179 = a179 * a140;
  a123 = a123 + a179;
  a179 = a60 * a60;
  a179 = a137 * a179;
  a135 = a135 * a179;
  a123 = a123 + a135;
  a140 = a140 * a179;
  a123 = a123 + a140;
  a140 = a38 * a38;
  a179 = a143 * a140;
  a135 = a142 * a179;
  a136 = a136 + a135;
  a179 = a179 * a148;
  a136 = a136 + a179;
  a179 = a56 * a56;
  a135 = a143 * a179;
  a142 = a142 * a135;
  a136 = a136 + a142;
  a148 = a148 * a135;
  a136 = a136 + a148;
  a140 = a140 * a149;
  a136 = a136 + a140;
  a179 = a179 * a149;
  a136 = a136 + a179;
  a179 = a137 * a60;
  a149 = a139 * a179;
  a140 = a15 * a149;
  a148 = cd_splat(2.0) * a140;
  a136 = a136 - a148;
  a148 = a1 * a137;
  a135 = a115 * a148;
  a142 = a15 * a135;
  a166 = cd_splat(2.0) * a142;
  a136 = a136 + a166;
  a148 = a139 * a148;
  a166 = a0 * a148;
  a53 = cd_splat(2.0) * a166;
  a136 = a136 + a53;
  a179 = a115 * a179;
  a53 = a0 * a179;
  a117 = cd_splat(2.0) * a53;
  a136 = a136 + a117;
  a136 = a136 + a123;
  a117 = a136 * a123;
  a142 = a142 - a140;
  a142 = a142 + a166;
  a142 = a142 + a53;
  a142 = a142 + a123;
  a53 = a142 * a142;
  a117 = a117 - a53;
  a123 = a123 / a117;
  a147 = a38 * a147;
  a147 = a147 * a28;
  a147 = a147 * a143;
  a38 = a38 * a150;
  a147 = a147 - a38;
  a38 = cd_splat(2.0) * a1;
  a38 = a38 * a115;
  a38 = a38 * a58;
  a38 = a38 * a137;
  a38 = a38 * a56;
  a38 = a38 * a96;
  a38 = a38 * a154;
  a147 = a147 + a38;
  a115 = a1 * a115;
  a115 = a115 * a58;
  a115 = a115 * a137;
  a115 = a115 * a56;
  a58 = a154 * a154;
  a115 = a115 * a58;
  a147 = a147 + a115;
  a139 = a1 * a139;
  a28 = a139 * a28;
  a28 = a28 * a137;
  a147 = a147 + a28;
  a141 = a141 * a56;
  a147 = a147 + a141;
  a158 = a158 * a56;
  a147 = a147 + a158;
  a159 = a159 * a60;
  a147 = a147 + a159;
  a160 = a160 * a60;
  a147 = a147 + a160;
  a161 = a161 * a56;
  a147 = a147 + a161;
  a14 = a15 * a14;
  a147 = a147 - a14;
  a154 = a96 * a154;
  a154 = cd_splat(2.0) * a154;
  a14 = a154 * a149;
  a14 = a14 * a0;
  a147 = a147 - a14;
  a14 = a149 * a0;
  a14 = a14 * a58;
  a147 = a147 - a14;
  a58 = a15 * a58;
  a14 = a148 * a58;
  a147 = a147 - a14;
  a154 = a15 * a154;
  a14 = a148 * a154;
  a147 = a147 - a14;
  a58 = a179 * a58;
  a147 = a147 - a58;
  a154 = a179 * a154;
  a147 = a147 - a154;
  a1 = a1 * a71;
  a147 = a147 - a1;
  a155 = a155 - a147;
  a45 = a45 * a52;
  a153 = a153 * a55;
  a45 = a45 - a153;
  a155 = a155 - a45;
  a123 = a123 * a155;
  a142 = a142 / a117;
  a139 = a139 * a74;
  a157 = a60 * a157;
  a139 = a139 + a157;
  a60 = a60 * a162;
  a139 = a139 + a60;
  a96 = a96 * a96;
  a0 = a0 * a96;
  a149 = a0 * a149;
  a139 = a139 + a149;
  a0 = a0 * a135;
  a139 = a139 - a0;
  a15 = a15 * a96;
  a148 = a148 * a15;
  a139 = a139 + a148;
  a179 = a179 * a15;
  a139 = a139 + a179;
  a139 = a139 - a1;
  a65 = a65 - a139;
  a4 = a4 * a52;
  a63 = a63 * a55;
  a4 = a4 - a63;
  a65 = a65 - a4;
  a4 = a142 * a65;
  a123 = a123 - a4;
  a138 = a138 + a123;
  a138 = a2 * a138;
  a75 = a75 + a138;
  res[0][12] = a75;
  a103 = cd_splat(2.0) * a103;
  a146 = a146 + a103;
  a33 = cd_splat(2.0) * a33;
  a146 = a146 + a33;
  a136 = a136 / a117;
  a136 = a136 * a65;
  a142 = a142 * a155;
  a136 = a136 - a142;
  a146 = a146 + a136;
  a2 = a2 * a146;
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
  a0 = arg[3][31];
  a14 = arg[3][17];
  a3 = arg[0][5];
  a12 = cd_vcos(a3);
  a15 = arg[3][19];
  a12 = a12 * a15;
  a5 = arg[0][6];
  a5 = a3 + a5;
  a1 = cd_vcos(a5);
  a11 = arg[3][20];
  a1 = a1 * a11;
  a12 = a12 + a1;
  a14 = a14 + a12;
  a2 = arg[3][29];
  a13 = a10 * a2;
  a17 = arg[3][30];
  a18 = a9 * a17;
  a13 = a13 - a18;
  a8 = a8 + a13;
  a14 = a14 - a8;
  a14 = a0 * a14;
  a8 = arg[3][32];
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
  a14 = arg[3][18];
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
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60;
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
  a30 = arg[4][31];
  a22 = arg[4][17];
  a21 = cd_vcos(a2);
  a34 = arg[4][19];
  a35 = a21 * a34;
  a3 = a2 + a3;
  a36 = cd_vcos(a3);
  a37 = arg[4][20];
  a38 = a36 * a37;
  a39 = a35 + a38;
  a40 = a22 + a39;
  a41 = arg[4][29];
  a42 = a24 * a41;
  a43 = arg[4][30];
  a44 = a6 * a43;
  a42 = a42 - a44;
  a44 = a4 + a42;
  a44 = a40 - a44;
  a45 = a30 * a44;
  a46 = arg[4][32];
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
  a49 = arg[4][18];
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
  a41 = arg[4][34];
  a37 = a45 * a41;
  a42 = a11 * a11;
  a20 = a12 * a12;
  a42 = a42 + a20;
  a37 = a37 * a42;
  a42 = arg[4][35];
  a42 = a45 * a42;
  a20 = a13 * a13;
  a42 = a42 * a20;
  a37 = a37 + a42;
  a42 = arg[4][36];
  a20 = a42 * a4;
  a46 = arg[4][37];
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
  a25 = a45 * a25;
  a39 = a26 * a25;
  a41 = a41 + a39;
  a7 = a7 * a8;
  a26 = a26 * a7;
  a41 = a41 + a26;
  a26 = a31 * a20;
  a8 = arg[4][11];
  a39 = arg[4][5];
  a38 = a19 * a39;
  a50 = a8 * a38;
  a51 = a26 * a50;
  a41 = a41 + a51;
  a51 = arg[4][10];
  a52 = a39 * a1;
  a53 = a51 * a52;
  a26 = a26 * a53;
  a41 = a41 + a26;
  a26 = arg[4][8];
  a54 = a26 * a26;
  a55 = arg[4][4];
  a56 = a16 * a16;
  a57 = a55 * a56;
  a58 = a54 * a57;
  a58 = a58 * a29;
  a41 = a41 + a58;
  a58 = arg[4][9];
  a59 = a58 * a58;
  a57 = a57 * a59;
  a57 = a57 * a29;
  a41 = a41 + a57;
  a57 = a0 * a0;
  a60 = a55 * a57;
  a54 = a54 * a60;
  a54 = a54 * a29;
  a41 = a41 + a54;
  a59 = a59 * a60;
  a59 = a59 * a29;
  a41 = a41 + a59;
  a17 = a17 * a17;
  a17 = a17 * a39;
  a56 = a56 * a17;
  a56 = a56 * a29;
  a41 = a41 + a56;
  a57 = a57 * a17;
  a57 = a57 * a29;
  a41 = a41 + a57;
  a52 = a8 * a52;
  a20 = a18 * a20;
  a57 = a52 * a20;
  a41 = a41 - a57;
  a52 = a18 * a52;
  a52 = a52 * a7;
  a41 = a41 - a52;
  a38 = a51 * a38;
  a20 = a38 * a20;
  a41 = a41 + a20;
  a38 = a18 * a38;
  a38 = a38 * a7;
  a41 = a41 + a38;
  a50 = a31 * a50;
  a50 = a50 * a7;
  a41 = a41 + a50;
  a53 = a31 * a53;
  a53 = a53 * a7;
  a41 = a41 + a53;
  a53 = a51 * a51;
  a50 = a19 * a19;
  a50 = a50 * a39;
  a38 = a53 * a50;
  a20 = a38 * a29;
  a41 = a41 + a20;
  a20 = a38 * a25;
  a41 = a41 + a20;
  a38 = a38 * a7;
  a41 = a41 + a38;
  a38 = a8 * a8;
  a50 = a50 * a38;
  a20 = a50 * a29;
  a41 = a41 + a20;
  a20 = a50 * a25;
  a41 = a41 + a20;
  a50 = a50 * a7;
  a41 = a41 + a50;
  a50 = a1 * a1;
  a50 = a39 * a50;
  a53 = a53 * a50;
  a20 = a53 * a29;
  a41 = a41 + a20;
  a20 = a53 * a25;
  a41 = a41 + a20;
  a53 = a53 * a7;
  a41 = a41 + a53;
  a38 = a38 * a50;
  a29 = a38 * a29;
  a41 = a41 + a29;
  a25 = a38 * a25;
  a41 = a41 + a25;
  a38 = a38 * a7;
  a41 = a41 + a38;
  a37 = a37 + a41;
  a41 = a58 * a42;
  a41 = a41 * a55;
  a41 = a41 * a0;
  a38 = a16 * a26;
  a38 = a38 * a42;
  a38 = a38 * a55;
  a16 = a16 * a58;
  a58 = a46 * a55;
  a16 = a16 * a58;
  a38 = a38 + a16;
  a16 = a42 * a39;
  a7 = a51 * a16;
  a7 = a19 * a7;
  a38 = a38 + a7;
  a7 = a46 * a39;
  a25 = a8 * a7;
  a19 = a19 * a25;
  a38 = a38 + a19;
  a41 = a41 - a38;
  a8 = a8 * a42;
  a8 = a8 * a39;
  a8 = a8 * a1;
  a41 = a41 + a8;
  a15 = a15 * a42;
  a8 = a55 * a15;
  a41 = a41 - a8;
  a33 = a33 * a46;
  a55 = a55 * a33;
  a41 = a41 - a55;
  a15 = a39 * a15;
  a41 = a41 - a15;
  a39 = a39 * a33;
  a41 = a41 - a39;
  a26 = a26 * a58;
  a0 = a0 * a26;
  a41 = a41 - a0;
  a51 = a51 * a7;
  a1 = a1 * a51;
  a41 = a41 - a1;
  a18 = a18 * a16;
  a41 = a41 - a18;
  a31 = a31 * a7;
  a41 = a41 - a31;
  a37 = a37 + a41;
  a14 = a45 * a14;
  a28 = a28 * a28;
  a27 = a27 * a27;
  a28 = a28 + a27;
  a14 = a14 * a28;
  a37 = a37 + a14;
  a14 = arg[4][23];
  a28 = a9 * a9;
  a27 = a45 * a28;
  a14 = a14 * a27;
  a41 = arg[4][24];
  a31 = a41 * a27;
  a14 = a14 + a31;
  a31 = a10 * a10;
  a31 = a45 * a31;
  a7 = a41 * a31;
  a14 = a14 + a7;
  a9 = a9 * a10;
  a41 = a41 * a9;
  a14 = a14 + a41;
  a41 = a47 * a28;
  a10 = arg[4][28];
  a7 = arg[4][22];
  a18 = a36 * a7;
  a16 = a10 * a18;
  a1 = a41 * a16;
  a14 = a14 + a1;
  a1 = arg[4][27];
  a51 = a7 * a3;
  a0 = a1 * a51;
  a41 = a41 * a0;
  a14 = a14 + a41;
  a41 = arg[4][25];
  a26 = a41 * a41;
  a58 = arg[4][21];
  a39 = a21 * a21;
  a33 = a58 * a39;
  a15 = a26 * a33;
  a15 = a15 * a27;
  a14 = a14 + a15;
  a15 = arg[4][26];
  a55 = a15 * a15;
  a33 = a33 * a55;
  a33 = a33 * a27;
  a14 = a14 + a33;
  a33 = a2 * a2;
  a8 = a58 * a33;
  a26 = a26 * a8;
  a26 = a26 * a27;
  a14 = a14 + a26;
  a55 = a55 * a8;
  a55 = a55 * a27;
  a14 = a14 + a55;
  a34 = a34 * a34;
  a34 = a34 * a7;
  a39 = a39 * a34;
  a39 = a39 * a27;
  a14 = a14 + a39;
  a33 = a33 * a34;
  a33 = a33 * a27;
  a14 = a14 + a33;
  a51 = a10 * a51;
  a28 = a35 * a28;
  a33 = a51 * a28;
  a14 = a14 - a33;
  a51 = a35 * a51;
  a51 = a51 * a9;
  a14 = a14 - a51;
  a18 = a1 * a18;
  a28 = a18 * a28;
  a14 = a14 + a28;
  a18 = a35 * a18;
  a18 = a18 * a9;
  a14 = a14 + a18;
  a16 = a47 * a16;
  a16 = a16 * a9;
  a14 = a14 + a16;
  a0 = a47 * a0;
  a0 = a0 * a9;
  a14 = a14 + a0;
  a0 = a1 * a1;
  a16 = a36 * a36;
  a16 = a16 * a7;
  a18 = a0 * a16;
  a28 = a18 * a27;
  a14 = a14 + a28;
  a28 = a18 * a31;
  a14 = a14 + a28;
  a18 = a18 * a9;
  a14 = a14 + a18;
  a18 = a10 * a10;
  a16 = a16 * a18;
  a28 = a16 * a27;
  a14 = a14 + a28;
  a28 = a16 * a31;
  a14 = a14 + a28;
  a16 = a16 * a9;
  a14 = a14 + a16;
  a16 = a3 * a3;
  a16 = a7 * a16;
  a0 = a0 * a16;
  a28 = a0 * a27;
  a14 = a14 + a28;
  a28 = a0 * a31;
  a14 = a14 + a28;
  a0 = a0 * a9;
  a14 = a14 + a0;
  a18 = a18 * a16;
  a27 = a18 * a27;
  a14 = a14 + a27;
  a31 = a18 * a31;
  a14 = a14 + a31;
  a18 = a18 * a9;
  a14 = a14 + a18;
  a37 = a37 + a14;
  a14 = a15 * a42;
  a14 = a14 * a58;
  a14 = a14 * a2;
  a18 = a21 * a41;
  a18 = a18 * a42;
  a18 = a18 * a58;
  a21 = a21 * a15;
  a15 = a46 * a58;
  a21 = a21 * a15;
  a18 = a18 + a21;
  a21 = a42 * a7;
  a9 = a1 * a21;
  a9 = a36 * a9;
  a18 = a18 + a9;
  a9 = a46 * a7;
  a31 = a10 * a9;
  a36 = a36 * a31;
  a18 = a18 + a36;
  a14 = a14 - a18;
  a10 = a10 * a42;
  a10 = a10 * a7;
  a10 = a10 * a3;
  a14 = a14 + a10;
  a22 = a22 * a42;
  a42 = a58 * a22;
  a14 = a14 - a42;
  a49 = a49 * a46;
  a58 = a58 * a49;
  a14 = a14 - a58;
  a22 = a7 * a22;
  a14 = a14 - a22;
  a7 = a7 * a49;
  a14 = a14 - a7;
  a41 = a41 * a15;
  a2 = a2 * a41;
  a14 = a14 - a2;
  a1 = a1 * a9;
  a3 = a3 * a1;
  a14 = a14 - a3;
  a35 = a35 * a21;
  a14 = a14 - a35;
  a47 = a47 * a9;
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
void two_arm_bar_mic_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_aoc_v(const cdv* const* arg, cdv* const* res);
void two_arm_bar_oic_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of two_arm_bar_FF, scalar and batch (template derive/templates/run_common.c).
 * ------------------------------------------------------------------------------------------- */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define two_arm_bar_FF_NA 2
#define two_arm_bar_FF_NQ 7
#define two_arm_bar_FF_NZ 7
#define two_arm_bar_FF_NY (2 * 7)
#define two_arm_bar_FF_NL 1
#define two_arm_bar_FF_NP 38

static const int two_arm_bar_FF_rigid[2] = {0, 0};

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

/* Summary metrics (manifest "metric_names", definitions: coopdyn.metrics) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s. */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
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

static void two_arm_bar_FF_acc_finish(const two_arm_bar_FF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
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
 * Batch of controlled runs of two_arm_bar_FF with the mic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_FF_mic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_FF_mic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_FF_mic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 7, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_FF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_FF_acc_init(&acc[l]);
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
#define two_arm_bar_FF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_FF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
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
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_FF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_FF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_FF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_FF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FF_cstep_v(a, o); }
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
 * Batch of controlled runs of two_arm_bar_FF with the aoc law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_FF_aoc_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_FF_aoc_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_FF_aoc_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 7, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_FF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_FF_acc_init(&acc[l]);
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
#define two_arm_bar_FF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_FF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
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
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_FF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_FF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_FF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_FF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FF_cstep_v(a, o); }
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
 * Batch of controlled runs of two_arm_bar_FF with the oic law (template derive/templates/batch_loop.c).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what two_arm_bar_FF_oic_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (2n), p (NP), cp (NCP), pp (NPP),
 * wp (NWP), w_ext (3), tau_max (2n), measure (1), mpar (4); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as two_arm_bar_FF_oic_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (2n), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int two_arm_bar_FF_oic_batch(
    long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* cp, const casadi_real* pp, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics)
{
  enum { W = CD_LANES, NA = 2, NQ = 7, NY = 2 * 7, NL = 1, NREC = 57, NPLANT = 30,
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
    two_arm_bar_FF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      two_arm_bar_FF_acc_init(&acc[l]);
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
#define two_arm_bar_FF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) two_arm_bar_FF_acc_finish(&acc[L], sat_time + m_ * 2 * NA, metrics + m_ * NMET); \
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
      for (i = 0; i < 2 * NA; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + 2 * NA, qd + 2 * NA, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          two_arm_bar_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          two_arm_bar_FF_fmeas_v(a, o);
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
          if (bad_cmd) { two_arm_bar_FF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; two_arm_bar_FF_crecord_v(a, o); }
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
          if (met_now) two_arm_bar_FF_acc_row(&acc[l], rw0, t, mpar + 4 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) two_arm_bar_FF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < 2 * NA; ++i) if (sat[i][l] > 0) sat_time[mem[l] * 2 * NA + i] += dt;
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; two_arm_bar_FF_cstep_v(a, o); }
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

CASADI_SYMBOL_EXPORT int two_arm_bar_FF_batch_lanes(void) { return CD_LANES; }
