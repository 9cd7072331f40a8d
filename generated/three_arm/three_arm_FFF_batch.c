/* coopdyn 0.2.0 generated file: DO NOT EDIT. SIMD batch loops of system 'three_arm', grasps FFF.
 * inputs hash 27601105c602209a; `make generate` rebuilds it from derive/ and the system file. */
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

static void three_arm_FFF_state_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3;
  a0 = arg[0][3];
  res[0][0] = a0;
  a0 = arg[0][4];
  res[0][1] = a0;
  a1 = arg[0][5];
  res[0][2] = a1;
  a1 = arg[0][6];
  res[0][3] = a1;
  a2 = arg[0][7];
  res[0][4] = a2;
  a2 = arg[0][8];
  res[0][5] = a2;
  a3 = arg[0][0];
  res[0][6] = a3;
  a3 = arg[0][1];
  res[0][7] = a3;
  a3 = arg[0][2];
  res[0][8] = a3;
  a3 = arg[0][12];
  res[1][0] = a3;
  a3 = arg[0][13];
  res[1][1] = a3;
  a3 = arg[0][14];
  res[1][2] = a3;
  a3 = arg[0][15];
  res[1][3] = a3;
  a3 = arg[0][16];
  res[1][4] = a3;
  a3 = arg[0][17];
  res[1][5] = a3;
  a3 = arg[0][9];
  res[1][6] = a3;
  a3 = arg[0][10];
  res[1][7] = a3;
  a3 = arg[0][11];
  res[1][8] = a3;
  a0 = cd_vsin(a0);
  res[2][0] = a0;
  a1 = cd_vsin(a1);
  res[2][1] = a1;
  a2 = cd_vsin(a2);
  res[2][2] = a2;
}
static void three_arm_FFF_cstep_v(const cdv* const* arg, cdv* const* res)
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
  cdv a176, a177, a178, a179, a180, a181, a182, a183, a184, a185, a186, a187, a188, a189, a190, a191;
  cdv a192, a193, a194, a195, a196, a197, a198, a199, a200, a201, a202, a203, a204, a205, a206, a207;
  cdv a208, a209, a210, a211, a212, a213, a214, a215, a216, a217, a218, a219, a220, a221, a222, a223;
  cdv a224, a225, a226, a227, a228, a229, a230, a231, a232, a233, a234, a235, a236, a237, a238, a239;
  cdv a240, a241, a242, a243, a244, a245, a246, a247, a248, a249, a250, a251;
  a0 = arg[0][0];
  a1 = arg[5][0];
  a2 = cd_splat(6.0);
  a2 = a1 / a2;
  a3 = arg[0][9];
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
  a23 = arg[0][11];
  a24 = a23 * a18;
  a24 = a3 - a24;
  a24 = a7 * a24;
  a25 = arg[0][10];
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
  a27 = arg[3][63];
  a28 = arg[3][65];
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
  a51 = arg[0][12];
  a52 = a50 * a51;
  a53 = arg[0][13];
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
  a75 = arg[0][14];
  a76 = a74 * a75;
  a77 = arg[0][15];
  a78 = a73 * a77;
  a76 = a76 + a78;
  a78 = a12 * a67;
  a79 = a9 * a69;
  a78 = a78 + a79;
  a79 = a23 * a78;
  a79 = a3 - a79;
  a76 = a76 + a79;
  a76 = a70 * a76;
  a66 = a66 - a76;
  a26 = a26 + a66;
  a76 = arg[3][56];
  a79 = arg[3][42];
  a80 = arg[0][7];
  a81 = cd_vcos(a80);
  a82 = arg[3][44];
  a83 = a81 * a82;
  a84 = arg[0][8];
  a85 = a80 + a84;
  a86 = cd_vcos(a85);
  a87 = arg[3][45];
  a88 = a86 * a87;
  a89 = a83 + a88;
  a90 = a79 + a89;
  a91 = arg[3][54];
  a92 = a9 * a91;
  a93 = arg[3][55];
  a94 = a12 * a93;
  a92 = a92 - a94;
  a94 = a0 + a92;
  a90 = a90 - a94;
  a90 = a76 * a90;
  a94 = arg[3][57];
  a95 = cd_vsin(a80);
  a96 = a82 * a95;
  a85 = cd_vsin(a85);
  a97 = a87 * a85;
  a98 = a96 + a97;
  a99 = arg[0][16];
  a100 = a98 * a99;
  a101 = arg[0][17];
  a102 = a97 * a101;
  a100 = a100 + a102;
  a12 = a12 * a91;
  a9 = a9 * a93;
  a12 = a12 + a9;
  a9 = a23 * a12;
  a9 = a3 - a9;
  a100 = a100 + a9;
  a100 = a94 * a100;
  a90 = a90 - a100;
  a26 = a26 + a90;
  a26 = a26 / a27;
  a100 = a4 * a26;
  a100 = a3 + a100;
  a9 = cd_splat(2.0) * a100;
  a9 = a3 + a9;
  a102 = a4 * a3;
  a102 = a0 + a102;
  a103 = a4 * a23;
  a103 = a8 + a103;
  a104 = cd_vcos(a103);
  a105 = a104 * a10;
  a103 = cd_vsin(a103);
  a106 = a103 * a13;
  a105 = a105 - a106;
  a106 = a102 + a105;
  a106 = a106 - a15;
  a106 = a7 * a106;
  a107 = a4 * a25;
  a107 = a17 + a107;
  a108 = a103 * a10;
  a109 = a104 * a13;
  a108 = a108 + a109;
  a109 = a107 + a108;
  a109 = a109 - a20;
  a109 = a16 * a109;
  a106 = a106 + a109;
  a109 = -a106;
  a109 = cd_b2d(a6 < a109);
  a106 = a21 * a106;
  a110 = arg[2][2];
  a14 = a14 * a16;
  a11 = a11 * a14;
  a11 = cd_vif0(a19, a11);
  a18 = a18 * a24;
  a18 = cd_vif0(a19, a18);
  a11 = a11 - a18;
  a11 = a110 + a11;
  a18 = arg[3][1];
  a24 = a18 + a50;
  a111 = a17 + a54;
  a24 = a24 - a111;
  a24 = a30 * a24;
  a111 = a41 * a51;
  a112 = a40 * a53;
  a111 = a111 + a112;
  a112 = a23 * a44;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a46 * a111;
  a24 = a24 + a111;
  a44 = a44 * a24;
  a54 = a54 * a42;
  a44 = a44 - a54;
  a11 = a11 + a44;
  a44 = arg[3][22];
  a54 = a44 + a74;
  a111 = a17 + a78;
  a54 = a54 - a111;
  a54 = a52 * a54;
  a111 = a65 * a75;
  a112 = a64 * a77;
  a111 = a111 + a112;
  a112 = a23 * a68;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a70 * a111;
  a54 = a54 + a111;
  a68 = a68 * a54;
  a78 = a78 * a66;
  a68 = a68 - a78;
  a11 = a11 + a68;
  a68 = arg[3][43];
  a78 = a68 + a98;
  a111 = a17 + a12;
  a78 = a78 - a111;
  a78 = a76 * a78;
  a111 = a89 * a99;
  a112 = a88 * a101;
  a111 = a111 + a112;
  a112 = a23 * a92;
  a112 = a25 + a112;
  a111 = a111 - a112;
  a111 = a94 * a111;
  a78 = a78 + a111;
  a92 = a92 * a78;
  a12 = a12 * a90;
  a92 = a92 - a12;
  a11 = a11 + a92;
  a92 = arg[3][64];
  a11 = a11 / a92;
  a12 = a4 * a11;
  a12 = a23 + a12;
  a111 = a12 * a108;
  a111 = a100 - a111;
  a111 = a7 * a111;
  a112 = arg[2][1];
  a19 = cd_vif0(a19, a14);
  a19 = a112 + a19;
  a14 = arg[3][66];
  a113 = a27 * a14;
  a19 = a19 + a113;
  a19 = a19 + a24;
  a19 = a19 + a54;
  a19 = a19 + a78;
  a19 = a19 / a27;
  a114 = a4 * a19;
  a114 = a25 + a114;
  a115 = a12 * a105;
  a115 = a114 + a115;
  a115 = a16 * a115;
  a111 = a111 + a115;
  a111 = a22 * a111;
  a106 = a106 + a111;
  a106 = -a106;
  a106 = cd_vfmax(a6, a106);
  a111 = a106 * a7;
  a115 = cd_vif0(a109, a111);
  a115 = a5 + a115;
  a115 = a115 + a29;
  a116 = a4 * a51;
  a116 = a32 + a116;
  a117 = cd_vcos(a116);
  a118 = a117 * a34;
  a119 = a4 * a53;
  a119 = a36 + a119;
  a119 = a116 + a119;
  a120 = cd_vcos(a119);
  a121 = a120 * a39;
  a122 = a118 + a121;
  a123 = a31 + a122;
  a124 = a104 * a43;
  a125 = a103 * a45;
  a124 = a124 - a125;
  a125 = a102 + a124;
  a123 = a123 - a125;
  a123 = a30 * a123;
  a116 = cd_vsin(a116);
  a125 = a34 * a116;
  a119 = cd_vsin(a119);
  a126 = a39 * a119;
  a127 = a125 + a126;
  a128 = arg[3][7];
  a129 = arg[3][10];
  a130 = a129 * a129;
  a131 = a38 * a38;
  a132 = arg[3][5];
  a131 = a131 * a132;
  a133 = a130 * a131;
  a133 = a128 + a133;
  a134 = arg[3][11];
  a135 = a134 * a134;
  a131 = a131 * a135;
  a133 = a133 + a131;
  a131 = a37 * a37;
  a131 = a132 * a131;
  a136 = a130 * a131;
  a133 = a133 + a136;
  a131 = a135 * a131;
  a133 = a133 + a131;
  a131 = arg[3][20];
  a136 = a133 + a131;
  a137 = arg[3][6];
  a138 = arg[3][8];
  a139 = a138 * a138;
  a140 = arg[3][4];
  a141 = a33 * a33;
  a142 = a140 * a141;
  a143 = a139 * a142;
  a143 = a137 + a143;
  a144 = arg[3][9];
  a145 = a144 * a144;
  a142 = a142 * a145;
  a143 = a143 + a142;
  a142 = a47 * a47;
  a146 = a140 * a142;
  a147 = a139 * a146;
  a143 = a143 + a147;
  a146 = a145 * a146;
  a143 = a143 + a146;
  a146 = a34 * a34;
  a146 = a146 * a132;
  a141 = a141 * a146;
  a143 = a143 + a141;
  a142 = a142 * a146;
  a143 = a143 + a142;
  a142 = a132 * a37;
  a141 = a134 * a142;
  a147 = a35 * a141;
  a148 = cd_splat(2.0) * a147;
  a143 = a143 - a148;
  a148 = a38 * a132;
  a149 = a129 * a148;
  a150 = a35 * a149;
  a151 = cd_splat(2.0) * a150;
  a143 = a143 + a151;
  a148 = a134 * a148;
  a151 = a48 * a148;
  a152 = cd_splat(2.0) * a151;
  a143 = a143 + a152;
  a142 = a129 * a142;
  a152 = a48 * a142;
  a153 = cd_splat(2.0) * a152;
  a143 = a143 + a153;
  a143 = a143 + a133;
  a153 = arg[3][19];
  a143 = a143 + a153;
  a154 = a143 * a136;
  a150 = a150 - a147;
  a150 = a150 + a151;
  a150 = a150 + a152;
  a150 = a150 + a133;
  a133 = a150 * a150;
  a154 = a154 - a133;
  a136 = a136 / a154;
  a133 = arg[1][0];
  a152 = a33 * a144;
  a152 = a152 * a28;
  a152 = a152 * a140;
  a151 = a14 * a140;
  a151 = a138 * a151;
  a33 = a33 * a151;
  a152 = a152 - a33;
  a33 = cd_splat(2.0) * a38;
  a33 = a33 * a129;
  a33 = a33 * a34;
  a33 = a33 * a132;
  a33 = a33 * a47;
  a33 = a33 * a51;
  a33 = a33 * a53;
  a152 = a152 + a33;
  a33 = a38 * a129;
  a33 = a33 * a34;
  a33 = a33 * a132;
  a33 = a33 * a47;
  a147 = a53 * a53;
  a33 = a33 * a147;
  a152 = a152 + a33;
  a33 = a38 * a134;
  a155 = a33 * a28;
  a155 = a155 * a132;
  a152 = a152 + a155;
  a138 = a138 * a28;
  a138 = a138 * a140;
  a155 = a138 * a47;
  a152 = a152 + a155;
  a155 = a144 * a14;
  a155 = a155 * a140;
  a156 = a155 * a47;
  a152 = a152 + a156;
  a156 = a129 * a28;
  a156 = a156 * a132;
  a157 = a156 * a37;
  a152 = a152 + a157;
  a157 = a134 * a14;
  a157 = a157 * a132;
  a158 = a157 * a37;
  a152 = a152 + a158;
  a158 = a28 * a34;
  a158 = a158 * a132;
  a47 = a158 * a47;
  a152 = a152 + a47;
  a47 = a14 * a132;
  a159 = a35 * a47;
  a152 = a152 - a159;
  a159 = a51 * a53;
  a159 = cd_splat(2.0) * a159;
  a160 = a159 * a141;
  a160 = a160 * a48;
  a152 = a152 - a160;
  a160 = a141 * a48;
  a160 = a160 * a147;
  a152 = a152 - a160;
  a147 = a35 * a147;
  a160 = a148 * a147;
  a152 = a152 - a160;
  a159 = a35 * a159;
  a160 = a148 * a159;
  a152 = a152 - a160;
  a147 = a142 * a147;
  a152 = a152 - a147;
  a159 = a142 * a159;
  a152 = a152 - a159;
  a159 = a129 * a47;
  a38 = a38 * a159;
  a152 = a152 - a38;
  a147 = arg[3][17];
  a160 = a147 * a51;
  a152 = a152 + a160;
  a152 = a133 - a152;
  a41 = a41 * a24;
  a50 = a50 * a42;
  a41 = a41 - a50;
  a152 = a152 - a41;
  a136 = a136 * a152;
  a150 = a150 / a154;
  a41 = arg[1][1];
  a50 = a28 * a132;
  a33 = a33 * a50;
  a160 = a129 * a50;
  a161 = a37 * a160;
  a33 = a33 + a161;
  a161 = a134 * a47;
  a37 = a37 * a161;
  a33 = a33 + a37;
  a37 = a51 * a51;
  a48 = a48 * a37;
  a141 = a48 * a141;
  a33 = a33 + a141;
  a48 = a48 * a149;
  a33 = a33 - a48;
  a35 = a35 * a37;
  a148 = a148 * a35;
  a33 = a33 + a148;
  a142 = a142 * a35;
  a33 = a33 + a142;
  a33 = a33 - a38;
  a38 = arg[3][18];
  a142 = a38 * a53;
  a33 = a33 + a142;
  a33 = a41 - a33;
  a40 = a40 * a24;
  a49 = a49 * a42;
  a40 = a40 - a49;
  a33 = a33 - a40;
  a40 = a150 * a33;
  a136 = a136 - a40;
  a40 = a4 * a136;
  a40 = a51 + a40;
  a49 = a127 * a40;
  a143 = a143 / a154;
  a143 = a143 * a33;
  a150 = a150 * a152;
  a143 = a143 - a150;
  a150 = a4 * a143;
  a150 = a53 + a150;
  a152 = a126 * a150;
  a49 = a49 + a152;
  a152 = a103 * a43;
  a33 = a104 * a45;
  a152 = a152 + a33;
  a33 = a12 * a152;
  a33 = a100 - a33;
  a49 = a49 + a33;
  a49 = a46 * a49;
  a123 = a123 - a49;
  a115 = a115 + a123;
  a49 = a4 * a75;
  a49 = a56 + a49;
  a33 = cd_vcos(a49);
  a154 = a33 * a58;
  a42 = a4 * a77;
  a42 = a60 + a42;
  a42 = a49 + a42;
  a24 = cd_vcos(a42);
  a142 = a24 * a63;
  a35 = a154 + a142;
  a148 = a55 + a35;
  a37 = a104 * a67;
  a48 = a103 * a69;
  a37 = a37 - a48;
  a48 = a102 + a37;
  a148 = a148 - a48;
  a148 = a52 * a148;
  a49 = cd_vsin(a49);
  a48 = a58 * a49;
  a42 = cd_vsin(a42);
  a149 = a63 * a42;
  a141 = a48 + a149;
  a162 = arg[3][28];
  a163 = arg[3][31];
  a164 = a163 * a163;
  a165 = a62 * a62;
  a166 = arg[3][26];
  a165 = a165 * a166;
  a167 = a164 * a165;
  a167 = a162 + a167;
  a168 = arg[3][32];
  a169 = a168 * a168;
  a165 = a165 * a169;
  a167 = a167 + a165;
  a165 = a61 * a61;
  a165 = a166 * a165;
  a170 = a164 * a165;
  a167 = a167 + a170;
  a165 = a169 * a165;
  a167 = a167 + a165;
  a165 = arg[3][41];
  a170 = a167 + a165;
  a171 = arg[3][27];
  a172 = arg[3][29];
  a173 = a172 * a172;
  a174 = arg[3][25];
  a175 = a57 * a57;
  a176 = a174 * a175;
  a177 = a173 * a176;
  a177 = a171 + a177;
  a178 = arg[3][30];
  a179 = a178 * a178;
  a176 = a176 * a179;
  a177 = a177 + a176;
  a176 = a71 * a71;
  a180 = a174 * a176;
  a181 = a173 * a180;
  a177 = a177 + a181;
  a180 = a179 * a180;
  a177 = a177 + a180;
  a180 = a58 * a58;
  a180 = a180 * a166;
  a175 = a175 * a180;
  a177 = a177 + a175;
  a176 = a176 * a180;
  a177 = a177 + a176;
  a176 = a166 * a61;
  a175 = a168 * a176;
  a181 = a59 * a175;
  a182 = cd_splat(2.0) * a181;
  a177 = a177 - a182;
  a182 = a62 * a166;
  a183 = a163 * a182;
  a184 = a59 * a183;
  a185 = cd_splat(2.0) * a184;
  a177 = a177 + a185;
  a182 = a168 * a182;
  a185 = a72 * a182;
  a186 = cd_splat(2.0) * a185;
  a177 = a177 + a186;
  a176 = a163 * a176;
  a186 = a72 * a176;
  a187 = cd_splat(2.0) * a186;
  a177 = a177 + a187;
  a177 = a177 + a167;
  a187 = arg[3][40];
  a177 = a177 + a187;
  a188 = a177 * a170;
  a184 = a184 - a181;
  a184 = a184 + a185;
  a184 = a184 + a186;
  a184 = a184 + a167;
  a167 = a184 * a184;
  a188 = a188 - a167;
  a170 = a170 / a188;
  a167 = arg[1][2];
  a186 = a57 * a178;
  a186 = a186 * a28;
  a186 = a186 * a174;
  a185 = a14 * a174;
  a185 = a172 * a185;
  a57 = a57 * a185;
  a186 = a186 - a57;
  a57 = cd_splat(2.0) * a62;
  a57 = a57 * a163;
  a57 = a57 * a58;
  a57 = a57 * a166;
  a57 = a57 * a71;
  a57 = a57 * a75;
  a57 = a57 * a77;
  a186 = a186 + a57;
  a57 = a62 * a163;
  a57 = a57 * a58;
  a57 = a57 * a166;
  a57 = a57 * a71;
  a181 = a77 * a77;
  a57 = a57 * a181;
  a186 = a186 + a57;
  a57 = a62 * a168;
  a189 = a57 * a28;
  a189 = a189 * a166;
  a186 = a186 + a189;
  a172 = a172 * a28;
  a172 = a172 * a174;
  a189 = a172 * a71;
  a186 = a186 + a189;
  a189 = a178 * a14;
  a189 = a189 * a174;
  a190 = a189 * a71;
  a186 = a186 + a190;
  a190 = a163 * a28;
  a190 = a190 * a166;
  a191 = a190 * a61;
  a186 = a186 + a191;
  a191 = a168 * a14;
  a191 = a191 * a166;
  a192 = a191 * a61;
  a186 = a186 + a192;
  a192 = a28 * a58;
  a192 = a192 * a166;
  a71 = a192 * a71;
  a186 = a186 + a71;
  a71 = a14 * a166;
  a193 = a59 * a71;
  a186 = a186 - a193;
  a193 = a75 * a77;
  a193 = cd_splat(2.0) * a193;
  a194 = a193 * a175;
  a194 = a194 * a72;
  a186 = a186 - a194;
  a194 = a175 * a72;
  a194 = a194 * a181;
  a186 = a186 - a194;
  a181 = a59 * a181;
  a194 = a182 * a181;
  a186 = a186 - a194;
  a193 = a59 * a193;
  a194 = a182 * a193;
  a186 = a186 - a194;
  a181 = a176 * a181;
  a186 = a186 - a181;
  a193 = a176 * a193;
  a186 = a186 - a193;
  a193 = a163 * a71;
  a62 = a62 * a193;
  a186 = a186 - a62;
  a181 = arg[3][38];
  a194 = a181 * a75;
  a186 = a186 + a194;
  a186 = a167 - a186;
  a65 = a65 * a54;
  a74 = a74 * a66;
  a65 = a65 - a74;
  a186 = a186 - a65;
  a170 = a170 * a186;
  a184 = a184 / a188;
  a65 = arg[1][3];
  a74 = a28 * a166;
  a57 = a57 * a74;
  a194 = a163 * a74;
  a195 = a61 * a194;
  a57 = a57 + a195;
  a195 = a168 * a71;
  a61 = a61 * a195;
  a57 = a57 + a61;
  a61 = a75 * a75;
  a72 = a72 * a61;
  a175 = a72 * a175;
  a57 = a57 + a175;
  a72 = a72 * a183;
  a57 = a57 - a72;
  a59 = a59 * a61;
  a182 = a182 * a59;
  a57 = a57 + a182;
  a176 = a176 * a59;
  a57 = a57 + a176;
  a57 = a57 - a62;
  a62 = arg[3][39];
  a176 = a62 * a77;
  a57 = a57 + a176;
  a57 = a65 - a57;
  a64 = a64 * a54;
  a73 = a73 * a66;
  a64 = a64 - a73;
  a57 = a57 - a64;
  a64 = a184 * a57;
  a170 = a170 - a64;
  a64 = a4 * a170;
  a64 = a75 + a64;
  a73 = a141 * a64;
  a177 = a177 / a188;
  a177 = a177 * a57;
  a184 = a184 * a186;
  a177 = a177 - a184;
  a184 = a4 * a177;
  a184 = a77 + a184;
  a186 = a149 * a184;
  a73 = a73 + a186;
  a186 = a103 * a67;
  a57 = a104 * a69;
  a186 = a186 + a57;
  a57 = a12 * a186;
  a57 = a100 - a57;
  a73 = a73 + a57;
  a73 = a70 * a73;
  a148 = a148 - a73;
  a115 = a115 + a148;
  a73 = a4 * a99;
  a73 = a80 + a73;
  a57 = cd_vcos(a73);
  a188 = a57 * a82;
  a66 = a4 * a101;
  a66 = a84 + a66;
  a66 = a73 + a66;
  a54 = cd_vcos(a66);
  a176 = a54 * a87;
  a59 = a188 + a176;
  a182 = a79 + a59;
  a61 = a104 * a91;
  a72 = a103 * a93;
  a61 = a61 - a72;
  a102 = a102 + a61;
  a182 = a182 - a102;
  a182 = a76 * a182;
  a73 = cd_vsin(a73);
  a102 = a82 * a73;
  a66 = cd_vsin(a66);
  a72 = a87 * a66;
  a183 = a102 + a72;
  a175 = arg[3][49];
  a196 = arg[3][52];
  a197 = a196 * a196;
  a198 = a86 * a86;
  a199 = arg[3][47];
  a198 = a198 * a199;
  a200 = a197 * a198;
  a200 = a175 + a200;
  a201 = arg[3][53];
  a202 = a201 * a201;
  a198 = a198 * a202;
  a200 = a200 + a198;
  a198 = a85 * a85;
  a198 = a199 * a198;
  a203 = a197 * a198;
  a200 = a200 + a203;
  a198 = a202 * a198;
  a200 = a200 + a198;
  a198 = arg[3][62];
  a203 = a200 + a198;
  a204 = arg[3][48];
  a205 = arg[3][50];
  a206 = a205 * a205;
  a207 = arg[3][46];
  a208 = a81 * a81;
  a209 = a207 * a208;
  a210 = a206 * a209;
  a210 = a204 + a210;
  a211 = arg[3][51];
  a212 = a211 * a211;
  a209 = a209 * a212;
  a210 = a210 + a209;
  a209 = a95 * a95;
  a213 = a207 * a209;
  a214 = a206 * a213;
  a210 = a210 + a214;
  a213 = a212 * a213;
  a210 = a210 + a213;
  a213 = a82 * a82;
  a213 = a213 * a199;
  a208 = a208 * a213;
  a210 = a210 + a208;
  a209 = a209 * a213;
  a210 = a210 + a209;
  a209 = a199 * a85;
  a208 = a201 * a209;
  a214 = a83 * a208;
  a215 = cd_splat(2.0) * a214;
  a210 = a210 - a215;
  a215 = a86 * a199;
  a216 = a196 * a215;
  a217 = a83 * a216;
  a218 = cd_splat(2.0) * a217;
  a210 = a210 + a218;
  a215 = a201 * a215;
  a218 = a96 * a215;
  a219 = cd_splat(2.0) * a218;
  a210 = a210 + a219;
  a209 = a196 * a209;
  a219 = a96 * a209;
  a220 = cd_splat(2.0) * a219;
  a210 = a210 + a220;
  a210 = a210 + a200;
  a220 = arg[3][61];
  a210 = a210 + a220;
  a221 = a210 * a203;
  a217 = a217 - a214;
  a217 = a217 + a218;
  a217 = a217 + a219;
  a217 = a217 + a200;
  a200 = a217 * a217;
  a221 = a221 - a200;
  a203 = a203 / a221;
  a200 = arg[1][4];
  a219 = a81 * a211;
  a219 = a219 * a28;
  a219 = a219 * a207;
  a218 = a14 * a207;
  a218 = a205 * a218;
  a81 = a81 * a218;
  a219 = a219 - a81;
  a81 = cd_splat(2.0) * a86;
  a81 = a81 * a196;
  a81 = a81 * a82;
  a81 = a81 * a199;
  a81 = a81 * a95;
  a81 = a81 * a99;
  a81 = a81 * a101;
  a219 = a219 + a81;
  a81 = a86 * a196;
  a81 = a81 * a82;
  a81 = a81 * a199;
  a81 = a81 * a95;
  a214 = a101 * a101;
  a81 = a81 * a214;
  a219 = a219 + a81;
  a81 = a86 * a201;
  a222 = a81 * a28;
  a222 = a222 * a199;
  a219 = a219 + a222;
  a205 = a205 * a28;
  a205 = a205 * a207;
  a222 = a205 * a95;
  a219 = a219 + a222;
  a222 = a211 * a14;
  a222 = a222 * a207;
  a223 = a222 * a95;
  a219 = a219 + a223;
  a223 = a196 * a28;
  a223 = a223 * a199;
  a224 = a223 * a85;
  a219 = a219 + a224;
  a224 = a201 * a14;
  a224 = a224 * a199;
  a225 = a224 * a85;
  a219 = a219 + a225;
  a225 = a28 * a82;
  a225 = a225 * a199;
  a95 = a225 * a95;
  a219 = a219 + a95;
  a14 = a14 * a199;
  a95 = a83 * a14;
  a219 = a219 - a95;
  a95 = a99 * a101;
  a95 = cd_splat(2.0) * a95;
  a226 = a95 * a208;
  a226 = a226 * a96;
  a219 = a219 - a226;
  a226 = a208 * a96;
  a226 = a226 * a214;
  a219 = a219 - a226;
  a214 = a83 * a214;
  a226 = a215 * a214;
  a219 = a219 - a226;
  a95 = a83 * a95;
  a226 = a215 * a95;
  a219 = a219 - a226;
  a214 = a209 * a214;
  a219 = a219 - a214;
  a95 = a209 * a95;
  a219 = a219 - a95;
  a95 = a196 * a14;
  a86 = a86 * a95;
  a219 = a219 - a86;
  a214 = arg[3][59];
  a226 = a214 * a99;
  a219 = a219 + a226;
  a219 = a200 - a219;
  a89 = a89 * a78;
  a98 = a98 * a90;
  a89 = a89 - a98;
  a219 = a219 - a89;
  a203 = a203 * a219;
  a217 = a217 / a221;
  a89 = arg[1][5];
  a98 = a28 * a199;
  a81 = a81 * a98;
  a226 = a196 * a98;
  a227 = a85 * a226;
  a81 = a81 + a227;
  a227 = a201 * a14;
  a85 = a85 * a227;
  a81 = a81 + a85;
  a85 = a99 * a99;
  a96 = a96 * a85;
  a208 = a96 * a208;
  a81 = a81 + a208;
  a96 = a96 * a216;
  a81 = a81 - a96;
  a83 = a83 * a85;
  a215 = a215 * a83;
  a81 = a81 + a215;
  a209 = a209 * a83;
  a81 = a81 + a209;
  a81 = a81 - a86;
  a86 = arg[3][60];
  a209 = a86 * a101;
  a81 = a81 + a209;
  a81 = a89 - a81;
  a88 = a88 * a78;
  a97 = a97 * a90;
  a88 = a88 - a97;
  a81 = a81 - a88;
  a88 = a217 * a81;
  a203 = a203 - a88;
  a88 = a4 * a203;
  a88 = a99 + a88;
  a97 = a183 * a88;
  a210 = a210 / a221;
  a210 = a210 * a81;
  a217 = a217 * a219;
  a210 = a210 - a217;
  a217 = a4 * a210;
  a217 = a101 + a217;
  a219 = a72 * a217;
  a97 = a97 + a219;
  a103 = a103 * a91;
  a104 = a104 * a93;
  a103 = a103 + a104;
  a104 = a12 * a103;
  a104 = a100 - a104;
  a97 = a97 + a104;
  a97 = a94 * a97;
  a182 = a182 - a97;
  a115 = a115 + a182;
  a115 = a115 / a27;
  a97 = a4 * a115;
  a97 = a3 + a97;
  a104 = cd_splat(2.0) * a97;
  a9 = a9 + a104;
  a100 = a4 * a100;
  a100 = a0 + a100;
  a104 = a4 * a12;
  a104 = a8 + a104;
  a219 = cd_vcos(a104);
  a81 = a219 * a10;
  a104 = cd_vsin(a104);
  a221 = a104 * a13;
  a81 = a81 - a221;
  a221 = a100 + a81;
  a221 = a221 - a15;
  a221 = a7 * a221;
  a90 = a4 * a114;
  a90 = a17 + a90;
  a78 = a104 * a10;
  a209 = a219 * a13;
  a78 = a78 + a209;
  a209 = a90 + a78;
  a209 = a209 - a20;
  a209 = a16 * a209;
  a221 = a221 + a209;
  a209 = -a221;
  a209 = cd_b2d(a6 < a209);
  a221 = a21 * a221;
  a106 = a106 * a16;
  a105 = a105 * a106;
  a105 = cd_vif0(a109, a105);
  a108 = a108 * a111;
  a108 = cd_vif0(a109, a108);
  a105 = a105 - a108;
  a105 = a110 + a105;
  a108 = a18 + a127;
  a111 = a107 + a152;
  a108 = a108 - a111;
  a108 = a30 * a108;
  a111 = a122 * a40;
  a83 = a121 * a150;
  a111 = a111 + a83;
  a83 = a12 * a124;
  a83 = a114 + a83;
  a111 = a111 - a83;
  a111 = a46 * a111;
  a108 = a108 + a111;
  a124 = a124 * a108;
  a152 = a152 * a123;
  a124 = a124 - a152;
  a105 = a105 + a124;
  a124 = a44 + a141;
  a152 = a107 + a186;
  a124 = a124 - a152;
  a124 = a52 * a124;
  a152 = a35 * a64;
  a111 = a142 * a184;
  a152 = a152 + a111;
  a111 = a12 * a37;
  a111 = a114 + a111;
  a152 = a152 - a111;
  a152 = a70 * a152;
  a124 = a124 + a152;
  a37 = a37 * a124;
  a186 = a186 * a148;
  a37 = a37 - a186;
  a105 = a105 + a37;
  a37 = a68 + a183;
  a107 = a107 + a103;
  a37 = a37 - a107;
  a37 = a76 * a37;
  a107 = a59 * a88;
  a186 = a176 * a217;
  a107 = a107 + a186;
  a186 = a12 * a61;
  a186 = a114 + a186;
  a107 = a107 - a186;
  a107 = a94 * a107;
  a37 = a37 + a107;
  a61 = a61 * a37;
  a103 = a103 * a182;
  a61 = a61 - a103;
  a105 = a105 + a61;
  a105 = a105 / a92;
  a61 = a4 * a105;
  a61 = a23 + a61;
  a103 = a61 * a78;
  a103 = a97 - a103;
  a103 = a7 * a103;
  a109 = cd_vif0(a109, a106);
  a109 = a112 + a109;
  a109 = a109 + a113;
  a109 = a109 + a108;
  a109 = a109 + a124;
  a109 = a109 + a37;
  a109 = a109 / a27;
  a106 = a4 * a109;
  a106 = a25 + a106;
  a107 = a61 * a81;
  a107 = a106 + a107;
  a107 = a16 * a107;
  a103 = a103 + a107;
  a103 = a22 * a103;
  a221 = a221 + a103;
  a221 = -a221;
  a221 = cd_vfmax(a6, a221);
  a103 = a221 * a7;
  a107 = cd_vif0(a209, a103);
  a107 = a5 + a107;
  a107 = a107 + a29;
  a186 = a4 * a40;
  a186 = a32 + a186;
  a152 = cd_vcos(a186);
  a111 = a152 * a34;
  a83 = a4 * a150;
  a83 = a36 + a83;
  a83 = a186 + a83;
  a215 = cd_vcos(a83);
  a85 = a215 * a39;
  a96 = a111 + a85;
  a216 = a31 + a96;
  a208 = a219 * a43;
  a228 = a104 * a45;
  a208 = a208 - a228;
  a228 = a100 + a208;
  a216 = a216 - a228;
  a216 = a30 * a216;
  a186 = cd_vsin(a186);
  a228 = a34 * a186;
  a83 = cd_vsin(a83);
  a229 = a39 * a83;
  a230 = a228 + a229;
  a231 = a120 * a120;
  a231 = a231 * a132;
  a232 = a130 * a231;
  a232 = a128 + a232;
  a231 = a231 * a135;
  a232 = a232 + a231;
  a231 = a119 * a119;
  a231 = a132 * a231;
  a233 = a130 * a231;
  a232 = a232 + a233;
  a231 = a135 * a231;
  a232 = a232 + a231;
  a231 = a232 + a131;
  a233 = a117 * a117;
  a234 = a140 * a233;
  a235 = a139 * a234;
  a235 = a137 + a235;
  a234 = a234 * a145;
  a235 = a235 + a234;
  a234 = a116 * a116;
  a236 = a140 * a234;
  a237 = a139 * a236;
  a235 = a235 + a237;
  a236 = a145 * a236;
  a235 = a235 + a236;
  a233 = a233 * a146;
  a235 = a235 + a233;
  a234 = a234 * a146;
  a235 = a235 + a234;
  a234 = a132 * a119;
  a233 = a134 * a234;
  a236 = a118 * a233;
  a237 = cd_splat(2.0) * a236;
  a235 = a235 - a237;
  a237 = a120 * a132;
  a238 = a129 * a237;
  a239 = a118 * a238;
  a240 = cd_splat(2.0) * a239;
  a235 = a235 + a240;
  a237 = a134 * a237;
  a240 = a125 * a237;
  a241 = cd_splat(2.0) * a240;
  a235 = a235 + a241;
  a234 = a129 * a234;
  a241 = a125 * a234;
  a242 = cd_splat(2.0) * a241;
  a235 = a235 + a242;
  a235 = a235 + a232;
  a235 = a235 + a153;
  a242 = a235 * a231;
  a239 = a239 - a236;
  a239 = a239 + a240;
  a239 = a239 + a241;
  a239 = a239 + a232;
  a232 = a239 * a239;
  a242 = a242 - a232;
  a231 = a231 / a242;
  a232 = a117 * a144;
  a232 = a232 * a28;
  a232 = a232 * a140;
  a117 = a117 * a151;
  a232 = a232 - a117;
  a117 = cd_splat(2.0) * a120;
  a117 = a117 * a129;
  a117 = a117 * a34;
  a117 = a117 * a132;
  a117 = a117 * a116;
  a117 = a117 * a40;
  a117 = a117 * a150;
  a232 = a232 + a117;
  a117 = a120 * a129;
  a117 = a117 * a34;
  a117 = a117 * a132;
  a117 = a117 * a116;
  a241 = a150 * a150;
  a117 = a117 * a241;
  a232 = a232 + a117;
  a117 = a120 * a134;
  a240 = a117 * a28;
  a240 = a240 * a132;
  a232 = a232 + a240;
  a240 = a138 * a116;
  a232 = a232 + a240;
  a240 = a155 * a116;
  a232 = a232 + a240;
  a240 = a156 * a119;
  a232 = a232 + a240;
  a240 = a157 * a119;
  a232 = a232 + a240;
  a116 = a158 * a116;
  a232 = a232 + a116;
  a116 = a118 * a47;
  a232 = a232 - a116;
  a116 = a40 * a150;
  a116 = cd_splat(2.0) * a116;
  a240 = a116 * a233;
  a240 = a240 * a125;
  a232 = a232 - a240;
  a240 = a233 * a125;
  a240 = a240 * a241;
  a232 = a232 - a240;
  a241 = a118 * a241;
  a240 = a237 * a241;
  a232 = a232 - a240;
  a116 = a118 * a116;
  a240 = a237 * a116;
  a232 = a232 - a240;
  a241 = a234 * a241;
  a232 = a232 - a241;
  a116 = a234 * a116;
  a232 = a232 - a116;
  a120 = a120 * a159;
  a232 = a232 - a120;
  a116 = a147 * a40;
  a232 = a232 + a116;
  a232 = a133 - a232;
  a122 = a122 * a108;
  a127 = a127 * a123;
  a122 = a122 - a127;
  a232 = a232 - a122;
  a231 = a231 * a232;
  a239 = a239 / a242;
  a117 = a117 * a50;
  a122 = a119 * a160;
  a117 = a117 + a122;
  a119 = a119 * a161;
  a117 = a117 + a119;
  a119 = a40 * a40;
  a125 = a125 * a119;
  a233 = a125 * a233;
  a117 = a117 + a233;
  a125 = a125 * a238;
  a117 = a117 - a125;
  a118 = a118 * a119;
  a237 = a237 * a118;
  a117 = a117 + a237;
  a234 = a234 * a118;
  a117 = a117 + a234;
  a117 = a117 - a120;
  a120 = a38 * a150;
  a117 = a117 + a120;
  a117 = a41 - a117;
  a121 = a121 * a108;
  a126 = a126 * a123;
  a121 = a121 - a126;
  a117 = a117 - a121;
  a121 = a239 * a117;
  a231 = a231 - a121;
  a121 = a4 * a231;
  a121 = a51 + a121;
  a126 = a230 * a121;
  a235 = a235 / a242;
  a235 = a235 * a117;
  a239 = a239 * a232;
  a235 = a235 - a239;
  a239 = a4 * a235;
  a239 = a53 + a239;
  a232 = a229 * a239;
  a126 = a126 + a232;
  a232 = a104 * a43;
  a117 = a219 * a45;
  a232 = a232 + a117;
  a117 = a61 * a232;
  a117 = a97 - a117;
  a126 = a126 + a117;
  a126 = a46 * a126;
  a216 = a216 - a126;
  a107 = a107 + a216;
  a126 = a4 * a64;
  a126 = a56 + a126;
  a117 = cd_vcos(a126);
  a242 = a117 * a58;
  a123 = a4 * a184;
  a123 = a60 + a123;
  a123 = a126 + a123;
  a108 = cd_vcos(a123);
  a120 = a108 * a63;
  a234 = a242 + a120;
  a118 = a55 + a234;
  a237 = a219 * a67;
  a119 = a104 * a69;
  a237 = a237 - a119;
  a119 = a100 + a237;
  a118 = a118 - a119;
  a118 = a52 * a118;
  a126 = cd_vsin(a126);
  a119 = a58 * a126;
  a123 = cd_vsin(a123);
  a125 = a63 * a123;
  a238 = a119 + a125;
  a233 = a24 * a24;
  a233 = a233 * a166;
  a122 = a164 * a233;
  a122 = a162 + a122;
  a233 = a233 * a169;
  a122 = a122 + a233;
  a233 = a42 * a42;
  a233 = a166 * a233;
  a127 = a164 * a233;
  a122 = a122 + a127;
  a233 = a169 * a233;
  a122 = a122 + a233;
  a233 = a122 + a165;
  a127 = a33 * a33;
  a116 = a174 * a127;
  a241 = a173 * a116;
  a241 = a171 + a241;
  a116 = a116 * a179;
  a241 = a241 + a116;
  a116 = a49 * a49;
  a240 = a174 * a116;
  a236 = a173 * a240;
  a241 = a241 + a236;
  a240 = a179 * a240;
  a241 = a241 + a240;
  a127 = a127 * a180;
  a241 = a241 + a127;
  a116 = a116 * a180;
  a241 = a241 + a116;
  a116 = a166 * a42;
  a127 = a168 * a116;
  a240 = a154 * a127;
  a236 = cd_splat(2.0) * a240;
  a241 = a241 - a236;
  a236 = a24 * a166;
  a243 = a163 * a236;
  a244 = a154 * a243;
  a245 = cd_splat(2.0) * a244;
  a241 = a241 + a245;
  a236 = a168 * a236;
  a245 = a48 * a236;
  a246 = cd_splat(2.0) * a245;
  a241 = a241 + a246;
  a116 = a163 * a116;
  a246 = a48 * a116;
  a247 = cd_splat(2.0) * a246;
  a241 = a241 + a247;
  a241 = a241 + a122;
  a241 = a241 + a187;
  a247 = a241 * a233;
  a244 = a244 - a240;
  a244 = a244 + a245;
  a244 = a244 + a246;
  a244 = a244 + a122;
  a122 = a244 * a244;
  a247 = a247 - a122;
  a233 = a233 / a247;
  a122 = a33 * a178;
  a122 = a122 * a28;
  a122 = a122 * a174;
  a33 = a33 * a185;
  a122 = a122 - a33;
  a33 = cd_splat(2.0) * a24;
  a33 = a33 * a163;
  a33 = a33 * a58;
  a33 = a33 * a166;
  a33 = a33 * a49;
  a33 = a33 * a64;
  a33 = a33 * a184;
  a122 = a122 + a33;
  a33 = a24 * a163;
  a33 = a33 * a58;
  a33 = a33 * a166;
  a33 = a33 * a49;
  a246 = a184 * a184;
  a33 = a33 * a246;
  a122 = a122 + a33;
  a33 = a24 * a168;
  a245 = a33 * a28;
  a245 = a245 * a166;
  a122 = a122 + a245;
  a245 = a172 * a49;
  a122 = a122 + a245;
  a245 = a189 * a49;
  a122 = a122 + a245;
  a245 = a190 * a42;
  a122 = a122 + a245;
  a245 = a191 * a42;
  a122 = a122 + a245;
  a49 = a192 * a49;
  a122 = a122 + a49;
  a49 = a154 * a71;
  a122 = a122 - a49;
  a49 = a64 * a184;
  a49 = cd_splat(2.0) * a49;
  a245 = a49 * a127;
  a245 = a245 * a48;
  a122 = a122 - a245;
  a245 = a127 * a48;
  a245 = a245 * a246;
  a122 = a122 - a245;
  a246 = a154 * a246;
  a245 = a236 * a246;
  a122 = a122 - a245;
  a49 = a154 * a49;
  a245 = a236 * a49;
  a122 = a122 - a245;
  a246 = a116 * a246;
  a122 = a122 - a246;
  a49 = a116 * a49;
  a122 = a122 - a49;
  a24 = a24 * a193;
  a122 = a122 - a24;
  a49 = a181 * a64;
  a122 = a122 + a49;
  a122 = a167 - a122;
  a35 = a35 * a124;
  a141 = a141 * a148;
  a35 = a35 - a141;
  a122 = a122 - a35;
  a233 = a233 * a122;
  a244 = a244 / a247;
  a33 = a33 * a74;
  a35 = a42 * a194;
  a33 = a33 + a35;
  a42 = a42 * a195;
  a33 = a33 + a42;
  a42 = a64 * a64;
  a48 = a48 * a42;
  a127 = a48 * a127;
  a33 = a33 + a127;
  a48 = a48 * a243;
  a33 = a33 - a48;
  a154 = a154 * a42;
  a236 = a236 * a154;
  a33 = a33 + a236;
  a116 = a116 * a154;
  a33 = a33 + a116;
  a33 = a33 - a24;
  a24 = a62 * a184;
  a33 = a33 + a24;
  a33 = a65 - a33;
  a142 = a142 * a124;
  a149 = a149 * a148;
  a142 = a142 - a149;
  a33 = a33 - a142;
  a142 = a244 * a33;
  a233 = a233 - a142;
  a142 = a4 * a233;
  a142 = a75 + a142;
  a149 = a238 * a142;
  a241 = a241 / a247;
  a241 = a241 * a33;
  a244 = a244 * a122;
  a241 = a241 - a244;
  a244 = a4 * a241;
  a244 = a77 + a244;
  a122 = a125 * a244;
  a149 = a149 + a122;
  a122 = a104 * a67;
  a33 = a219 * a69;
  a122 = a122 + a33;
  a33 = a61 * a122;
  a33 = a97 - a33;
  a149 = a149 + a33;
  a149 = a70 * a149;
  a118 = a118 - a149;
  a107 = a107 + a118;
  a149 = a4 * a88;
  a149 = a80 + a149;
  a33 = cd_vcos(a149);
  a247 = a33 * a82;
  a148 = a4 * a217;
  a148 = a84 + a148;
  a148 = a149 + a148;
  a124 = cd_vcos(a148);
  a24 = a124 * a87;
  a116 = a247 + a24;
  a154 = a79 + a116;
  a236 = a219 * a91;
  a42 = a104 * a93;
  a236 = a236 - a42;
  a100 = a100 + a236;
  a154 = a154 - a100;
  a154 = a76 * a154;
  a149 = cd_vsin(a149);
  a100 = a82 * a149;
  a148 = cd_vsin(a148);
  a42 = a87 * a148;
  a48 = a100 + a42;
  a243 = a54 * a54;
  a243 = a243 * a199;
  a127 = a197 * a243;
  a127 = a175 + a127;
  a243 = a243 * a202;
  a127 = a127 + a243;
  a243 = a66 * a66;
  a243 = a199 * a243;
  a35 = a197 * a243;
  a127 = a127 + a35;
  a243 = a202 * a243;
  a127 = a127 + a243;
  a243 = a127 + a198;
  a35 = a57 * a57;
  a141 = a207 * a35;
  a49 = a206 * a141;
  a49 = a204 + a49;
  a141 = a141 * a212;
  a49 = a49 + a141;
  a141 = a73 * a73;
  a246 = a207 * a141;
  a245 = a206 * a246;
  a49 = a49 + a245;
  a246 = a212 * a246;
  a49 = a49 + a246;
  a35 = a35 * a213;
  a49 = a49 + a35;
  a141 = a141 * a213;
  a49 = a49 + a141;
  a141 = a199 * a66;
  a35 = a201 * a141;
  a246 = a188 * a35;
  a245 = cd_splat(2.0) * a246;
  a49 = a49 - a245;
  a245 = a54 * a199;
  a240 = a196 * a245;
  a248 = a188 * a240;
  a249 = cd_splat(2.0) * a248;
  a49 = a49 + a249;
  a245 = a201 * a245;
  a249 = a102 * a245;
  a250 = cd_splat(2.0) * a249;
  a49 = a49 + a250;
  a141 = a196 * a141;
  a250 = a102 * a141;
  a251 = cd_splat(2.0) * a250;
  a49 = a49 + a251;
  a49 = a49 + a127;
  a49 = a49 + a220;
  a251 = a49 * a243;
  a248 = a248 - a246;
  a248 = a248 + a249;
  a248 = a248 + a250;
  a248 = a248 + a127;
  a127 = a248 * a248;
  a251 = a251 - a127;
  a243 = a243 / a251;
  a127 = a57 * a211;
  a127 = a127 * a28;
  a127 = a127 * a207;
  a57 = a57 * a218;
  a127 = a127 - a57;
  a57 = cd_splat(2.0) * a54;
  a57 = a57 * a196;
  a57 = a57 * a82;
  a57 = a57 * a199;
  a57 = a57 * a73;
  a57 = a57 * a88;
  a57 = a57 * a217;
  a127 = a127 + a57;
  a57 = a54 * a196;
  a57 = a57 * a82;
  a57 = a57 * a199;
  a57 = a57 * a73;
  a250 = a217 * a217;
  a57 = a57 * a250;
  a127 = a127 + a57;
  a57 = a54 * a201;
  a249 = a57 * a28;
  a249 = a249 * a199;
  a127 = a127 + a249;
  a249 = a205 * a73;
  a127 = a127 + a249;
  a249 = a222 * a73;
  a127 = a127 + a249;
  a249 = a223 * a66;
  a127 = a127 + a249;
  a249 = a224 * a66;
  a127 = a127 + a249;
  a73 = a225 * a73;
  a127 = a127 + a73;
  a73 = a188 * a14;
  a127 = a127 - a73;
  a73 = a88 * a217;
  a73 = cd_splat(2.0) * a73;
  a249 = a73 * a35;
  a249 = a249 * a102;
  a127 = a127 - a249;
  a249 = a35 * a102;
  a249 = a249 * a250;
  a127 = a127 - a249;
  a250 = a188 * a250;
  a249 = a245 * a250;
  a127 = a127 - a249;
  a73 = a188 * a73;
  a249 = a245 * a73;
  a127 = a127 - a249;
  a250 = a141 * a250;
  a127 = a127 - a250;
  a73 = a141 * a73;
  a127 = a127 - a73;
  a54 = a54 * a95;
  a127 = a127 - a54;
  a73 = a214 * a88;
  a127 = a127 + a73;
  a127 = a200 - a127;
  a59 = a59 * a37;
  a183 = a183 * a182;
  a59 = a59 - a183;
  a127 = a127 - a59;
  a243 = a243 * a127;
  a248 = a248 / a251;
  a57 = a57 * a98;
  a59 = a66 * a226;
  a57 = a57 + a59;
  a66 = a66 * a227;
  a57 = a57 + a66;
  a66 = a88 * a88;
  a102 = a102 * a66;
  a35 = a102 * a35;
  a57 = a57 + a35;
  a102 = a102 * a240;
  a57 = a57 - a102;
  a188 = a188 * a66;
  a245 = a245 * a188;
  a57 = a57 + a245;
  a141 = a141 * a188;
  a57 = a57 + a141;
  a57 = a57 - a54;
  a54 = a86 * a217;
  a57 = a57 + a54;
  a57 = a89 - a57;
  a176 = a176 * a37;
  a72 = a72 * a182;
  a176 = a176 - a72;
  a57 = a57 - a176;
  a176 = a248 * a57;
  a243 = a243 - a176;
  a176 = a4 * a243;
  a176 = a99 + a176;
  a72 = a48 * a176;
  a49 = a49 / a251;
  a49 = a49 * a57;
  a248 = a248 * a127;
  a49 = a49 - a248;
  a4 = a4 * a49;
  a4 = a101 + a4;
  a248 = a42 * a4;
  a72 = a72 + a248;
  a104 = a104 * a91;
  a219 = a219 * a93;
  a104 = a104 + a219;
  a219 = a61 * a104;
  a219 = a97 - a219;
  a72 = a72 + a219;
  a72 = a94 * a72;
  a154 = a154 - a72;
  a107 = a107 + a154;
  a107 = a107 / a27;
  a72 = a1 * a107;
  a72 = a3 + a72;
  a9 = a9 + a72;
  a9 = a2 * a9;
  a9 = a0 + a9;
  res[0][0] = a9;
  a114 = cd_splat(2.0) * a114;
  a114 = a25 + a114;
  a9 = cd_splat(2.0) * a106;
  a114 = a114 + a9;
  a221 = a221 * a16;
  a9 = cd_vif0(a209, a221);
  a9 = a112 + a9;
  a9 = a9 + a113;
  a219 = a18 + a230;
  a248 = a90 + a232;
  a219 = a219 - a248;
  a219 = a30 * a219;
  a248 = a96 * a121;
  a127 = a85 * a239;
  a248 = a248 + a127;
  a127 = a61 * a208;
  a127 = a106 + a127;
  a248 = a248 - a127;
  a248 = a46 * a248;
  a219 = a219 + a248;
  a9 = a9 + a219;
  a248 = a44 + a238;
  a127 = a90 + a122;
  a248 = a248 - a127;
  a248 = a52 * a248;
  a127 = a234 * a142;
  a57 = a120 * a244;
  a127 = a127 + a57;
  a57 = a61 * a237;
  a57 = a106 + a57;
  a127 = a127 - a57;
  a127 = a70 * a127;
  a248 = a248 + a127;
  a9 = a9 + a248;
  a127 = a68 + a48;
  a90 = a90 + a104;
  a127 = a127 - a90;
  a127 = a76 * a127;
  a90 = a116 * a176;
  a57 = a24 * a4;
  a90 = a90 + a57;
  a57 = a61 * a236;
  a57 = a106 + a57;
  a90 = a90 - a57;
  a90 = a94 * a90;
  a127 = a127 + a90;
  a9 = a9 + a127;
  a9 = a9 / a27;
  a90 = a1 * a9;
  a90 = a25 + a90;
  a114 = a114 + a90;
  a114 = a2 * a114;
  a114 = a17 + a114;
  res[0][1] = a114;
  a12 = cd_splat(2.0) * a12;
  a12 = a23 + a12;
  a114 = cd_splat(2.0) * a61;
  a12 = a12 + a114;
  a81 = a81 * a221;
  a81 = cd_vif0(a209, a81);
  a78 = a78 * a103;
  a209 = cd_vif0(a209, a78);
  a81 = a81 - a209;
  a81 = a110 + a81;
  a208 = a208 * a219;
  a232 = a232 * a216;
  a208 = a208 - a232;
  a81 = a81 + a208;
  a237 = a237 * a248;
  a122 = a122 * a118;
  a237 = a237 - a122;
  a81 = a81 + a237;
  a236 = a236 * a127;
  a104 = a104 * a154;
  a236 = a236 - a104;
  a81 = a81 + a236;
  a81 = a81 / a92;
  a236 = a1 * a81;
  a236 = a23 + a236;
  a12 = a12 + a236;
  a12 = a2 * a12;
  a12 = a8 + a12;
  res[0][2] = a12;
  a40 = cd_splat(2.0) * a40;
  a40 = a51 + a40;
  a12 = cd_splat(2.0) * a121;
  a40 = a40 + a12;
  a12 = a215 * a215;
  a12 = a12 * a132;
  a104 = a130 * a12;
  a104 = a128 + a104;
  a12 = a12 * a135;
  a104 = a104 + a12;
  a12 = a83 * a83;
  a12 = a132 * a12;
  a237 = a130 * a12;
  a104 = a104 + a237;
  a12 = a135 * a12;
  a104 = a104 + a12;
  a12 = a104 + a131;
  a237 = a152 * a152;
  a122 = a140 * a237;
  a208 = a139 * a122;
  a208 = a137 + a208;
  a122 = a122 * a145;
  a208 = a208 + a122;
  a122 = a186 * a186;
  a232 = a140 * a122;
  a209 = a139 * a232;
  a208 = a208 + a209;
  a232 = a145 * a232;
  a208 = a208 + a232;
  a237 = a237 * a146;
  a208 = a208 + a237;
  a122 = a122 * a146;
  a208 = a208 + a122;
  a122 = a132 * a83;
  a237 = a134 * a122;
  a232 = a111 * a237;
  a209 = cd_splat(2.0) * a232;
  a208 = a208 - a209;
  a209 = a215 * a132;
  a78 = a129 * a209;
  a103 = a111 * a78;
  a221 = cd_splat(2.0) * a103;
  a208 = a208 + a221;
  a209 = a134 * a209;
  a221 = a228 * a209;
  a114 = cd_splat(2.0) * a221;
  a208 = a208 + a114;
  a122 = a129 * a122;
  a114 = a228 * a122;
  a57 = cd_splat(2.0) * a114;
  a208 = a208 + a57;
  a208 = a208 + a104;
  a208 = a208 + a153;
  a57 = a208 * a12;
  a103 = a103 - a232;
  a103 = a103 + a221;
  a103 = a103 + a114;
  a103 = a103 + a104;
  a104 = a103 * a103;
  a57 = a57 - a104;
  a12 = a12 / a57;
  a104 = a152 * a144;
  a104 = a104 * a28;
  a104 = a104 * a140;
  a152 = a152 * a151;
  a104 = a104 - a152;
  a152 = cd_splat(2.0) * a215;
  a152 = a152 * a129;
  a152 = a152 * a34;
  a152 = a152 * a132;
  a152 = a152 * a186;
  a152 = a152 * a121;
  a152 = a152 * a239;
  a104 = a104 + a152;
  a152 = a215 * a129;
  a152 = a152 * a34;
  a152 = a152 * a132;
  a152 = a152 * a186;
  a114 = a239 * a239;
  a152 = a152 * a114;
  a104 = a104 + a152;
  a152 = a215 * a134;
  a221 = a152 * a28;
  a221 = a221 * a132;
  a104 = a104 + a221;
  a221 = a138 * a186;
  a104 = a104 + a221;
  a221 = a155 * a186;
  a104 = a104 + a221;
  a221 = a156 * a83;
  a104 = a104 + a221;
  a221 = a157 * a83;
  a104 = a104 + a221;
  a186 = a158 * a186;
  a104 = a104 + a186;
  a186 = a111 * a47;
  a104 = a104 - a186;
  a186 = a121 * a239;
  a186 = cd_splat(2.0) * a186;
  a221 = a186 * a237;
  a221 = a221 * a228;
  a104 = a104 - a221;
  a221 = a237 * a228;
  a221 = a221 * a114;
  a104 = a104 - a221;
  a114 = a111 * a114;
  a221 = a209 * a114;
  a104 = a104 - a221;
  a186 = a111 * a186;
  a221 = a209 * a186;
  a104 = a104 - a221;
  a114 = a122 * a114;
  a104 = a104 - a114;
  a186 = a122 * a186;
  a104 = a104 - a186;
  a215 = a215 * a159;
  a104 = a104 - a215;
  a186 = a147 * a121;
  a104 = a104 + a186;
  a104 = a133 - a104;
  a96 = a96 * a219;
  a230 = a230 * a216;
  a96 = a96 - a230;
  a104 = a104 - a96;
  a12 = a12 * a104;
  a103 = a103 / a57;
  a152 = a152 * a50;
  a96 = a83 * a160;
  a152 = a152 + a96;
  a83 = a83 * a161;
  a152 = a152 + a83;
  a83 = a121 * a121;
  a228 = a228 * a83;
  a237 = a228 * a237;
  a152 = a152 + a237;
  a228 = a228 * a78;
  a152 = a152 - a228;
  a111 = a111 * a83;
  a209 = a209 * a111;
  a152 = a152 + a209;
  a122 = a122 * a111;
  a152 = a152 + a122;
  a152 = a152 - a215;
  a215 = a38 * a239;
  a152 = a152 + a215;
  a152 = a41 - a152;
  a85 = a85 * a219;
  a229 = a229 * a216;
  a85 = a85 - a229;
  a152 = a152 - a85;
  a85 = a103 * a152;
  a12 = a12 - a85;
  a85 = a1 * a12;
  a85 = a51 + a85;
  a40 = a40 + a85;
  a40 = a2 * a40;
  a40 = a32 + a40;
  res[0][3] = a40;
  a150 = cd_splat(2.0) * a150;
  a150 = a53 + a150;
  a40 = cd_splat(2.0) * a239;
  a150 = a150 + a40;
  a208 = a208 / a57;
  a208 = a208 * a152;
  a103 = a103 * a104;
  a208 = a208 - a103;
  a103 = a1 * a208;
  a103 = a53 + a103;
  a150 = a150 + a103;
  a150 = a2 * a150;
  a150 = a36 + a150;
  res[0][4] = a150;
  a64 = cd_splat(2.0) * a64;
  a64 = a75 + a64;
  a150 = cd_splat(2.0) * a142;
  a64 = a64 + a150;
  a150 = a108 * a108;
  a150 = a150 * a166;
  a104 = a164 * a150;
  a104 = a162 + a104;
  a150 = a150 * a169;
  a104 = a104 + a150;
  a150 = a123 * a123;
  a150 = a166 * a150;
  a152 = a164 * a150;
  a104 = a104 + a152;
  a150 = a169 * a150;
  a104 = a104 + a150;
  a150 = a104 + a165;
  a152 = a117 * a117;
  a57 = a174 * a152;
  a40 = a173 * a57;
  a40 = a171 + a40;
  a57 = a57 * a179;
  a40 = a40 + a57;
  a57 = a126 * a126;
  a229 = a174 * a57;
  a216 = a173 * a229;
  a40 = a40 + a216;
  a229 = a179 * a229;
  a40 = a40 + a229;
  a152 = a152 * a180;
  a40 = a40 + a152;
  a57 = a57 * a180;
  a40 = a40 + a57;
  a57 = a166 * a123;
  a152 = a168 * a57;
  a229 = a242 * a152;
  a216 = cd_splat(2.0) * a229;
  a40 = a40 - a216;
  a216 = a108 * a166;
  a219 = a163 * a216;
  a215 = a242 * a219;
  a122 = cd_splat(2.0) * a215;
  a40 = a40 + a122;
  a216 = a168 * a216;
  a122 = a119 * a216;
  a111 = cd_splat(2.0) * a122;
  a40 = a40 + a111;
  a57 = a163 * a57;
  a111 = a119 * a57;
  a209 = cd_splat(2.0) * a111;
  a40 = a40 + a209;
  a40 = a40 + a104;
  a40 = a40 + a187;
  a209 = a40 * a150;
  a215 = a215 - a229;
  a215 = a215 + a122;
  a215 = a215 + a111;
  a215 = a215 + a104;
  a104 = a215 * a215;
  a209 = a209 - a104;
  a150 = a150 / a209;
  a104 = a117 * a178;
  a104 = a104 * a28;
  a104 = a104 * a174;
  a117 = a117 * a185;
  a104 = a104 - a117;
  a117 = cd_splat(2.0) * a108;
  a117 = a117 * a163;
  a117 = a117 * a58;
  a117 = a117 * a166;
  a117 = a117 * a126;
  a117 = a117 * a142;
  a117 = a117 * a244;
  a104 = a104 + a117;
  a117 = a108 * a163;
  a117 = a117 * a58;
  a117 = a117 * a166;
  a117 = a117 * a126;
  a111 = a244 * a244;
  a117 = a117 * a111;
  a104 = a104 + a117;
  a117 = a108 * a168;
  a122 = a117 * a28;
  a122 = a122 * a166;
  a104 = a104 + a122;
  a122 = a172 * a126;
  a104 = a104 + a122;
  a122 = a189 * a126;
  a104 = a104 + a122;
  a122 = a190 * a123;
  a104 = a104 + a122;
  a122 = a191 * a123;
  a104 = a104 + a122;
  a126 = a192 * a126;
  a104 = a104 + a126;
  a126 = a242 * a71;
  a104 = a104 - a126;
  a126 = a142 * a244;
  a126 = cd_splat(2.0) * a126;
  a122 = a126 * a152;
  a122 = a122 * a119;
  a104 = a104 - a122;
  a122 = a152 * a119;
  a122 = a122 * a111;
  a104 = a104 - a122;
  a111 = a242 * a111;
  a122 = a216 * a111;
  a104 = a104 - a122;
  a126 = a242 * a126;
  a122 = a216 * a126;
  a104 = a104 - a122;
  a111 = a57 * a111;
  a104 = a104 - a111;
  a126 = a57 * a126;
  a104 = a104 - a126;
  a108 = a108 * a193;
  a104 = a104 - a108;
  a126 = a181 * a142;
  a104 = a104 + a126;
  a104 = a167 - a104;
  a234 = a234 * a248;
  a238 = a238 * a118;
  a234 = a234 - a238;
  a104 = a104 - a234;
  a150 = a150 * a104;
  a215 = a215 / a209;
  a117 = a117 * a74;
  a234 = a123 * a194;
  a117 = a117 + a234;
  a123 = a123 * a195;
  a117 = a117 + a123;
  a123 = a142 * a142;
  a119 = a119 * a123;
  a152 = a119 * a152;
  a117 = a117 + a152;
  a119 = a119 * a219;
  a117 = a117 - a119;
  a242 = a242 * a123;
  a216 = a216 * a242;
  a117 = a117 + a216;
  a57 = a57 * a242;
  a117 = a117 + a57;
  a117 = a117 - a108;
  a108 = a62 * a244;
  a117 = a117 + a108;
  a117 = a65 - a117;
  a120 = a120 * a248;
  a125 = a125 * a118;
  a120 = a120 - a125;
  a117 = a117 - a120;
  a120 = a215 * a117;
  a150 = a150 - a120;
  a120 = a1 * a150;
  a120 = a75 + a120;
  a64 = a64 + a120;
  a64 = a2 * a64;
  a64 = a56 + a64;
  res[0][5] = a64;
  a184 = cd_splat(2.0) * a184;
  a184 = a77 + a184;
  a64 = cd_splat(2.0) * a244;
  a184 = a184 + a64;
  a40 = a40 / a209;
  a40 = a40 * a117;
  a215 = a215 * a104;
  a40 = a40 - a215;
  a215 = a1 * a40;
  a215 = a77 + a215;
  a184 = a184 + a215;
  a184 = a2 * a184;
  a184 = a60 + a184;
  res[0][6] = a184;
  a88 = cd_splat(2.0) * a88;
  a88 = a99 + a88;
  a184 = cd_splat(2.0) * a176;
  a88 = a88 + a184;
  a184 = a124 * a124;
  a184 = a184 * a199;
  a104 = a197 * a184;
  a104 = a175 + a104;
  a184 = a184 * a202;
  a104 = a104 + a184;
  a184 = a148 * a148;
  a184 = a199 * a184;
  a117 = a197 * a184;
  a104 = a104 + a117;
  a184 = a202 * a184;
  a104 = a104 + a184;
  a184 = a104 + a198;
  a117 = a33 * a33;
  a209 = a207 * a117;
  a64 = a206 * a209;
  a64 = a204 + a64;
  a209 = a209 * a212;
  a64 = a64 + a209;
  a209 = a149 * a149;
  a125 = a207 * a209;
  a118 = a206 * a125;
  a64 = a64 + a118;
  a125 = a212 * a125;
  a64 = a64 + a125;
  a117 = a117 * a213;
  a64 = a64 + a117;
  a209 = a209 * a213;
  a64 = a64 + a209;
  a209 = a199 * a148;
  a117 = a201 * a209;
  a125 = a247 * a117;
  a118 = cd_splat(2.0) * a125;
  a64 = a64 - a118;
  a118 = a124 * a199;
  a248 = a196 * a118;
  a108 = a247 * a248;
  a57 = cd_splat(2.0) * a108;
  a64 = a64 + a57;
  a118 = a201 * a118;
  a57 = a100 * a118;
  a242 = cd_splat(2.0) * a57;
  a64 = a64 + a242;
  a209 = a196 * a209;
  a242 = a100 * a209;
  a216 = cd_splat(2.0) * a242;
  a64 = a64 + a216;
  a64 = a64 + a104;
  a64 = a64 + a220;
  a216 = a64 * a184;
  a108 = a108 - a125;
  a108 = a108 + a57;
  a108 = a108 + a242;
  a108 = a108 + a104;
  a104 = a108 * a108;
  a216 = a216 - a104;
  a184 = a184 / a216;
  a104 = a33 * a211;
  a104 = a104 * a28;
  a104 = a104 * a207;
  a33 = a33 * a218;
  a104 = a104 - a33;
  a33 = cd_splat(2.0) * a124;
  a33 = a33 * a196;
  a33 = a33 * a82;
  a33 = a33 * a199;
  a33 = a33 * a149;
  a33 = a33 * a176;
  a33 = a33 * a4;
  a104 = a104 + a33;
  a33 = a124 * a196;
  a33 = a33 * a82;
  a33 = a33 * a199;
  a33 = a33 * a149;
  a242 = a4 * a4;
  a33 = a33 * a242;
  a104 = a104 + a33;
  a33 = a124 * a201;
  a57 = a33 * a28;
  a57 = a57 * a199;
  a104 = a104 + a57;
  a57 = a205 * a149;
  a104 = a104 + a57;
  a57 = a222 * a149;
  a104 = a104 + a57;
  a57 = a223 * a148;
  a104 = a104 + a57;
  a57 = a224 * a148;
  a104 = a104 + a57;
  a149 = a225 * a149;
  a104 = a104 + a149;
  a149 = a247 * a14;
  a104 = a104 - a149;
  a149 = a176 * a4;
  a149 = cd_splat(2.0) * a149;
  a57 = a149 * a117;
  a57 = a57 * a100;
  a104 = a104 - a57;
  a57 = a117 * a100;
  a57 = a57 * a242;
  a104 = a104 - a57;
  a242 = a247 * a242;
  a57 = a118 * a242;
  a104 = a104 - a57;
  a149 = a247 * a149;
  a57 = a118 * a149;
  a104 = a104 - a57;
  a242 = a209 * a242;
  a104 = a104 - a242;
  a149 = a209 * a149;
  a104 = a104 - a149;
  a124 = a124 * a95;
  a104 = a104 - a124;
  a149 = a214 * a176;
  a104 = a104 + a149;
  a104 = a200 - a104;
  a116 = a116 * a127;
  a48 = a48 * a154;
  a116 = a116 - a48;
  a104 = a104 - a116;
  a184 = a184 * a104;
  a108 = a108 / a216;
  a33 = a33 * a98;
  a116 = a148 * a226;
  a33 = a33 + a116;
  a148 = a148 * a227;
  a33 = a33 + a148;
  a148 = a176 * a176;
  a100 = a100 * a148;
  a117 = a100 * a117;
  a33 = a33 + a117;
  a100 = a100 * a248;
  a33 = a33 - a100;
  a247 = a247 * a148;
  a118 = a118 * a247;
  a33 = a33 + a118;
  a209 = a209 * a247;
  a33 = a33 + a209;
  a33 = a33 - a124;
  a124 = a86 * a4;
  a33 = a33 + a124;
  a33 = a89 - a33;
  a24 = a24 * a127;
  a42 = a42 * a154;
  a24 = a24 - a42;
  a33 = a33 - a24;
  a24 = a108 * a33;
  a184 = a184 - a24;
  a24 = a1 * a184;
  a24 = a99 + a24;
  a88 = a88 + a24;
  a88 = a2 * a88;
  a88 = a80 + a88;
  res[0][7] = a88;
  a217 = cd_splat(2.0) * a217;
  a217 = a101 + a217;
  a88 = cd_splat(2.0) * a4;
  a217 = a217 + a88;
  a64 = a64 / a216;
  a64 = a64 * a33;
  a108 = a108 * a104;
  a64 = a64 - a108;
  a108 = a1 * a64;
  a108 = a101 + a108;
  a217 = a217 + a108;
  a217 = a2 * a217;
  a217 = a84 + a217;
  res[0][8] = a217;
  a115 = cd_splat(2.0) * a115;
  a26 = a26 + a115;
  a107 = cd_splat(2.0) * a107;
  a26 = a26 + a107;
  a97 = a1 * a97;
  a0 = a0 + a97;
  a61 = a1 * a61;
  a8 = a8 + a61;
  a61 = cd_vcos(a8);
  a97 = a61 * a10;
  a8 = cd_vsin(a8);
  a107 = a8 * a13;
  a97 = a97 - a107;
  a107 = a0 + a97;
  a107 = a107 - a15;
  a107 = a7 * a107;
  a106 = a1 * a106;
  a17 = a17 + a106;
  a10 = a8 * a10;
  a13 = a61 * a13;
  a10 = a10 + a13;
  a13 = a17 + a10;
  a13 = a13 - a20;
  a13 = a16 * a13;
  a107 = a107 + a13;
  a13 = -a107;
  a13 = cd_b2d(a6 < a13);
  a21 = a21 * a107;
  a107 = a236 * a10;
  a107 = a72 - a107;
  a107 = a7 * a107;
  a20 = a236 * a97;
  a20 = a90 + a20;
  a20 = a16 * a20;
  a107 = a107 + a20;
  a22 = a22 * a107;
  a21 = a21 + a22;
  a21 = -a21;
  a6 = cd_vfmax(a6, a21);
  a7 = a6 * a7;
  a21 = cd_vif0(a13, a7);
  a5 = a5 + a21;
  a5 = a5 + a29;
  a121 = a1 * a121;
  a32 = a32 + a121;
  a121 = cd_vcos(a32);
  a29 = a121 * a34;
  a239 = a1 * a239;
  a36 = a36 + a239;
  a36 = a32 + a36;
  a239 = cd_vcos(a36);
  a21 = a239 * a39;
  a22 = a29 + a21;
  a31 = a31 + a22;
  a107 = a61 * a43;
  a20 = a8 * a45;
  a107 = a107 - a20;
  a20 = a0 + a107;
  a31 = a31 - a20;
  a31 = a30 * a31;
  a32 = cd_vsin(a32);
  a20 = a34 * a32;
  a36 = cd_vsin(a36);
  a39 = a39 * a36;
  a106 = a20 + a39;
  a15 = a106 * a85;
  a115 = a39 * a103;
  a15 = a15 + a115;
  a43 = a8 * a43;
  a45 = a61 * a45;
  a43 = a43 + a45;
  a45 = a236 * a43;
  a45 = a72 - a45;
  a15 = a15 + a45;
  a15 = a46 * a15;
  a31 = a31 - a15;
  a5 = a5 + a31;
  a142 = a1 * a142;
  a56 = a56 + a142;
  a142 = cd_vcos(a56);
  a15 = a142 * a58;
  a244 = a1 * a244;
  a60 = a60 + a244;
  a60 = a56 + a60;
  a244 = cd_vcos(a60);
  a45 = a244 * a63;
  a115 = a15 + a45;
  a55 = a55 + a115;
  a217 = a61 * a67;
  a104 = a8 * a69;
  a217 = a217 - a104;
  a104 = a0 + a217;
  a55 = a55 - a104;
  a55 = a52 * a55;
  a56 = cd_vsin(a56);
  a104 = a58 * a56;
  a60 = cd_vsin(a60);
  a63 = a63 * a60;
  a33 = a104 + a63;
  a216 = a33 * a120;
  a88 = a63 * a215;
  a216 = a216 + a88;
  a67 = a8 * a67;
  a69 = a61 * a69;
  a67 = a67 + a69;
  a69 = a236 * a67;
  a69 = a72 - a69;
  a216 = a216 + a69;
  a216 = a70 * a216;
  a55 = a55 - a216;
  a5 = a5 + a55;
  a176 = a1 * a176;
  a80 = a80 + a176;
  a176 = cd_vcos(a80);
  a216 = a176 * a82;
  a1 = a1 * a4;
  a84 = a84 + a1;
  a84 = a80 + a84;
  a1 = cd_vcos(a84);
  a4 = a1 * a87;
  a69 = a216 + a4;
  a79 = a79 + a69;
  a88 = a61 * a91;
  a42 = a8 * a93;
  a88 = a88 - a42;
  a0 = a0 + a88;
  a79 = a79 - a0;
  a79 = a76 * a79;
  a80 = cd_vsin(a80);
  a0 = a82 * a80;
  a84 = cd_vsin(a84);
  a87 = a87 * a84;
  a42 = a0 + a87;
  a154 = a42 * a24;
  a127 = a87 * a108;
  a154 = a154 + a127;
  a8 = a8 * a91;
  a61 = a61 * a93;
  a8 = a8 + a61;
  a61 = a236 * a8;
  a72 = a72 - a61;
  a154 = a154 + a72;
  a154 = a94 * a154;
  a79 = a79 - a154;
  a5 = a5 + a79;
  a5 = a5 / a27;
  a26 = a26 + a5;
  a26 = a2 * a26;
  a3 = a3 + a26;
  res[0][9] = a3;
  a109 = cd_splat(2.0) * a109;
  a19 = a19 + a109;
  a9 = cd_splat(2.0) * a9;
  a19 = a19 + a9;
  a6 = a6 * a16;
  a16 = cd_vif0(a13, a6);
  a112 = a112 + a16;
  a112 = a112 + a113;
  a18 = a18 + a106;
  a113 = a17 + a43;
  a18 = a18 - a113;
  a30 = a30 * a18;
  a18 = a22 * a85;
  a113 = a21 * a103;
  a18 = a18 + a113;
  a113 = a236 * a107;
  a113 = a90 + a113;
  a18 = a18 - a113;
  a46 = a46 * a18;
  a30 = a30 + a46;
  a112 = a112 + a30;
  a44 = a44 + a33;
  a46 = a17 + a67;
  a44 = a44 - a46;
  a52 = a52 * a44;
  a44 = a115 * a120;
  a46 = a45 * a215;
  a44 = a44 + a46;
  a46 = a236 * a217;
  a46 = a90 + a46;
  a44 = a44 - a46;
  a70 = a70 * a44;
  a52 = a52 + a70;
  a112 = a112 + a52;
  a68 = a68 + a42;
  a17 = a17 + a8;
  a68 = a68 - a17;
  a76 = a76 * a68;
  a68 = a69 * a24;
  a17 = a4 * a108;
  a68 = a68 + a17;
  a236 = a236 * a88;
  a90 = a90 + a236;
  a68 = a68 - a90;
  a94 = a94 * a68;
  a76 = a76 + a94;
  a112 = a112 + a76;
  a112 = a112 / a27;
  a19 = a19 + a112;
  a19 = a2 * a19;
  a25 = a25 + a19;
  res[0][10] = a25;
  a105 = cd_splat(2.0) * a105;
  a11 = a11 + a105;
  a81 = cd_splat(2.0) * a81;
  a11 = a11 + a81;
  a97 = a97 * a6;
  a97 = cd_vif0(a13, a97);
  a10 = a10 * a7;
  a13 = cd_vif0(a13, a10);
  a97 = a97 - a13;
  a110 = a110 + a97;
  a107 = a107 * a30;
  a43 = a43 * a31;
  a107 = a107 - a43;
  a110 = a110 + a107;
  a217 = a217 * a52;
  a67 = a67 * a55;
  a217 = a217 - a67;
  a110 = a110 + a217;
  a88 = a88 * a76;
  a8 = a8 * a79;
  a88 = a88 - a8;
  a110 = a110 + a88;
  a110 = a110 / a92;
  a11 = a11 + a110;
  a11 = a2 * a11;
  a23 = a23 + a11;
  res[0][11] = a23;
  a231 = cd_splat(2.0) * a231;
  a136 = a136 + a231;
  a12 = cd_splat(2.0) * a12;
  a136 = a136 + a12;
  a12 = a239 * a239;
  a12 = a12 * a132;
  a231 = a130 * a12;
  a128 = a128 + a231;
  a12 = a12 * a135;
  a128 = a128 + a12;
  a12 = a36 * a36;
  a12 = a132 * a12;
  a130 = a130 * a12;
  a128 = a128 + a130;
  a135 = a135 * a12;
  a128 = a128 + a135;
  a131 = a128 + a131;
  a135 = a121 * a121;
  a12 = a140 * a135;
  a130 = a139 * a12;
  a137 = a137 + a130;
  a12 = a12 * a145;
  a137 = a137 + a12;
  a12 = a32 * a32;
  a130 = a140 * a12;
  a139 = a139 * a130;
  a137 = a137 + a139;
  a145 = a145 * a130;
  a137 = a137 + a145;
  a135 = a135 * a146;
  a137 = a137 + a135;
  a12 = a12 * a146;
  a137 = a137 + a12;
  a12 = a132 * a36;
  a146 = a134 * a12;
  a135 = a29 * a146;
  a145 = cd_splat(2.0) * a135;
  a137 = a137 - a145;
  a145 = a239 * a132;
  a130 = a129 * a145;
  a139 = a29 * a130;
  a231 = cd_splat(2.0) * a139;
  a137 = a137 + a231;
  a145 = a134 * a145;
  a231 = a20 * a145;
  a23 = cd_splat(2.0) * a231;
  a137 = a137 + a23;
  a12 = a129 * a12;
  a23 = a20 * a12;
  a11 = cd_splat(2.0) * a23;
  a137 = a137 + a11;
  a137 = a137 + a128;
  a137 = a137 + a153;
  a153 = a137 * a131;
  a139 = a139 - a135;
  a139 = a139 + a231;
  a139 = a139 + a23;
  a139 = a139 + a128;
  a128 = a139 * a139;
  a153 = a153 - a128;
  a131 = a131 / a153;
  a144 = a121 * a144;
  a144 = a144 * a28;
  a144 = a144 * a140;
  a121 = a121 * a151;
  a144 = a144 - a121;
  a121 = cd_splat(2.0) * a239;
  a121 = a121 * a129;
  a121 = a121 * a34;
  a121 = a121 * a132;
  a121 = a121 * a32;
  a121 = a121 * a85;
  a121 = a121 * a103;
  a144 = a144 + a121;
  a129 = a239 * a129;
  a129 = a129 * a34;
  a129 = a129 * a132;
  a129 = a129 * a32;
  a34 = a103 * a103;
  a129 = a129 * a34;
  a144 = a144 + a129;
  a134 = a239 * a134;
  a129 = a134 * a28;
  a129 = a129 * a132;
  a144 = a144 + a129;
  a138 = a138 * a32;
  a144 = a144 + a138;
  a155 = a155 * a32;
  a144 = a144 + a155;
  a156 = a156 * a36;
  a144 = a144 + a156;
  a157 = a157 * a36;
  a144 = a144 + a157;
  a158 = a158 * a32;
  a144 = a144 + a158;
  a47 = a29 * a47;
  a144 = a144 - a47;
  a47 = a85 * a103;
  a47 = cd_splat(2.0) * a47;
  a158 = a47 * a146;
  a158 = a158 * a20;
  a144 = a144 - a158;
  a158 = a146 * a20;
  a158 = a158 * a34;
  a144 = a144 - a158;
  a34 = a29 * a34;
  a158 = a145 * a34;
  a144 = a144 - a158;
  a47 = a29 * a47;
  a158 = a145 * a47;
  a144 = a144 - a158;
  a34 = a12 * a34;
  a144 = a144 - a34;
  a47 = a12 * a47;
  a144 = a144 - a47;
  a239 = a239 * a159;
  a144 = a144 - a239;
  a147 = a147 * a85;
  a144 = a144 + a147;
  a133 = a133 - a144;
  a22 = a22 * a30;
  a106 = a106 * a31;
  a22 = a22 - a106;
  a133 = a133 - a22;
  a131 = a131 * a133;
  a139 = a139 / a153;
  a134 = a134 * a50;
  a160 = a36 * a160;
  a134 = a134 + a160;
  a36 = a36 * a161;
  a134 = a134 + a36;
  a85 = a85 * a85;
  a20 = a20 * a85;
  a146 = a20 * a146;
  a134 = a134 + a146;
  a20 = a20 * a130;
  a134 = a134 - a20;
  a29 = a29 * a85;
  a145 = a145 * a29;
  a134 = a134 + a145;
  a12 = a12 * a29;
  a134 = a134 + a12;
  a134 = a134 - a239;
  a38 = a38 * a103;
  a134 = a134 + a38;
  a41 = a41 - a134;
  a21 = a21 * a30;
  a39 = a39 * a31;
  a21 = a21 - a39;
  a41 = a41 - a21;
  a21 = a139 * a41;
  a131 = a131 - a21;
  a136 = a136 + a131;
  a136 = a2 * a136;
  a51 = a51 + a136;
  res[0][12] = a51;
  a235 = cd_splat(2.0) * a235;
  a143 = a143 + a235;
  a208 = cd_splat(2.0) * a208;
  a143 = a143 + a208;
  a137 = a137 / a153;
  a137 = a137 * a41;
  a139 = a139 * a133;
  a137 = a137 - a139;
  a143 = a143 + a137;
  a143 = a2 * a143;
  a53 = a53 + a143;
  res[0][13] = a53;
  a233 = cd_splat(2.0) * a233;
  a170 = a170 + a233;
  a150 = cd_splat(2.0) * a150;
  a170 = a170 + a150;
  a150 = a244 * a244;
  a150 = a150 * a166;
  a233 = a164 * a150;
  a162 = a162 + a233;
  a150 = a150 * a169;
  a162 = a162 + a150;
  a150 = a60 * a60;
  a150 = a166 * a150;
  a164 = a164 * a150;
  a162 = a162 + a164;
  a169 = a169 * a150;
  a162 = a162 + a169;
  a165 = a162 + a165;
  a169 = a142 * a142;
  a150 = a174 * a169;
  a164 = a173 * a150;
  a171 = a171 + a164;
  a150 = a150 * a179;
  a171 = a171 + a150;
  a150 = a56 * a56;
  a164 = a174 * a150;
  a173 = a173 * a164;
  a171 = a171 + a173;
  a179 = a179 * a164;
  a171 = a171 + a179;
  a169 = a169 * a180;
  a171 = a171 + a169;
  a150 = a150 * a180;
  a171 = a171 + a150;
  a150 = a166 * a60;
  a180 = a168 * a150;
  a169 = a15 * a180;
  a179 = cd_splat(2.0) * a169;
  a171 = a171 - a179;
  a179 = a244 * a166;
  a164 = a163 * a179;
  a173 = a15 * a164;
  a233 = cd_splat(2.0) * a173;
  a171 = a171 + a233;
  a179 = a168 * a179;
  a233 = a104 * a179;
  a53 = cd_splat(2.0) * a233;
  a171 = a171 + a53;
  a150 = a163 * a150;
  a53 = a104 * a150;
  a143 = cd_splat(2.0) * a53;
  a171 = a171 + a143;
  a171 = a171 + a162;
  a171 = a171 + a187;
  a187 = a171 * a165;
  a173 = a173 - a169;
  a173 = a173 + a233;
  a173 = a173 + a53;
  a173 = a173 + a162;
  a162 = a173 * a173;
  a187 = a187 - a162;
  a165 = a165 / a187;
  a178 = a142 * a178;
  a178 = a178 * a28;
  a178 = a178 * a174;
  a142 = a142 * a185;
  a178 = a178 - a142;
  a142 = cd_splat(2.0) * a244;
  a142 = a142 * a163;
  a142 = a142 * a58;
  a142 = a142 * a166;
  a142 = a142 * a56;
  a142 = a142 * a120;
  a142 = a142 * a215;
  a178 = a178 + a142;
  a163 = a244 * a163;
  a163 = a163 * a58;
  a163 = a163 * a166;
  a163 = a163 * a56;
  a58 = a215 * a215;
  a163 = a163 * a58;
  a178 = a178 + a163;
  a168 = a244 * a168;
  a163 = a168 * a28;
  a163 = a163 * a166;
  a178 = a178 + a163;
  a172 = a172 * a56;
  a178 = a178 + a172;
  a189 = a189 * a56;
  a178 = a178 + a189;
  a190 = a190 * a60;
  a178 = a178 + a190;
  a191 = a191 * a60;
  a178 = a178 + a191;
  a192 = a192 * a56;
  a178 = a178 + a192;
  a71 = a15 * a71;
  a178 = a178 - a71;
  a71 = a120 * a215;
  a71 = cd_splat(2.0) * a71;
  a192 = a71 * a180;
  a192 = a192 * a104;
  a178 = a178 - a192;
  a192 = a180 * a104;
  a192 = a192 * a58;
  a178 = a178 - a192;
  a58 = a15 * a58;
  a192 = a179 * a58;
  a178 = a178 - a192;
  a71 = a15 * a71;
  a192 = a179 * a71;
  a178 = a178 - a192;
  a58 = a150 * a58;
  a178 = a178 - a58;
  a71 = a150 * a71;
  a178 = a178 - a71;
  a244 = a244 * a193;
  a178 = a178 - a244;
  a181 = a181 * a120;
  a178 = a178 + a181;
  a167 = a167 - a178;
  a115 = a115 * a52;
  a33 = a33 * a55;
  a115 = a115 - a33;
  a167 = a167 - a115;
  a165 = a165 * a167;
  a173 = a173 / a187;
  a168 = a168 * a74;
  a194 = a60 * a194;
  a168 = a168 + a194;
  a60 = a60 * a195;
  a168 = a168 + a60;
  a120 = a120 * a120;
  a104 = a104 * a120;
  a180 = a104 * a180;
  a168 = a168 + a180;
  a104 = a104 * a164;
  a168 = a168 - a104;
  a15 = a15 * a120;
  a179 = a179 * a15;
  a168 = a168 + a179;
  a150 = a150 * a15;
  a168 = a168 + a150;
  a168 = a168 - a244;
  a62 = a62 * a215;
  a168 = a168 + a62;
  a65 = a65 - a168;
  a45 = a45 * a52;
  a63 = a63 * a55;
  a45 = a45 - a63;
  a65 = a65 - a45;
  a45 = a173 * a65;
  a165 = a165 - a45;
  a170 = a170 + a165;
  a170 = a2 * a170;
  a75 = a75 + a170;
  res[0][14] = a75;
  a241 = cd_splat(2.0) * a241;
  a177 = a177 + a241;
  a40 = cd_splat(2.0) * a40;
  a177 = a177 + a40;
  a171 = a171 / a187;
  a171 = a171 * a65;
  a173 = a173 * a167;
  a171 = a171 - a173;
  a177 = a177 + a171;
  a177 = a2 * a177;
  a77 = a77 + a177;
  res[0][15] = a77;
  a243 = cd_splat(2.0) * a243;
  a203 = a203 + a243;
  a184 = cd_splat(2.0) * a184;
  a203 = a203 + a184;
  a184 = a1 * a1;
  a184 = a184 * a199;
  a243 = a197 * a184;
  a175 = a175 + a243;
  a184 = a184 * a202;
  a175 = a175 + a184;
  a184 = a84 * a84;
  a184 = a199 * a184;
  a197 = a197 * a184;
  a175 = a175 + a197;
  a202 = a202 * a184;
  a175 = a175 + a202;
  a198 = a175 + a198;
  a202 = a176 * a176;
  a184 = a207 * a202;
  a197 = a206 * a184;
  a204 = a204 + a197;
  a184 = a184 * a212;
  a204 = a204 + a184;
  a184 = a80 * a80;
  a197 = a207 * a184;
  a206 = a206 * a197;
  a204 = a204 + a206;
  a212 = a212 * a197;
  a204 = a204 + a212;
  a202 = a202 * a213;
  a204 = a204 + a202;
  a184 = a184 * a213;
  a204 = a204 + a184;
  a184 = a199 * a84;
  a213 = a201 * a184;
  a202 = a216 * a213;
  a212 = cd_splat(2.0) * a202;
  a204 = a204 - a212;
  a212 = a1 * a199;
  a197 = a196 * a212;
  a206 = a216 * a197;
  a243 = cd_splat(2.0) * a206;
  a204 = a204 + a243;
  a212 = a201 * a212;
  a243 = a0 * a212;
  a77 = cd_splat(2.0) * a243;
  a204 = a204 + a77;
  a184 = a196 * a184;
  a77 = a0 * a184;
  a177 = cd_splat(2.0) * a77;
  a204 = a204 + a177;
  a204 = a204 + a175;
  a204 = a204 + a220;
  a220 = a204 * a198;
  a206 = a206 - a202;
  a206 = a206 + a243;
  a206 = a206 + a77;
  a206 = a206 + a175;
  a175 = a206 * a206;
  a220 = a220 - a175;
  a198 = a198 / a220;
  a211 = a176 * a211;
  a211 = a211 * a28;
  a211 = a211 * a207;
  a176 = a176 * a218;
  a211 = a211 - a176;
  a176 = cd_splat(2.0) * a1;
  a176 = a176 * a196;
  a176 = a176 * a82;
  a176 = a176 * a199;
  a176 = a176 * a80;
  a176 = a176 * a24;
  a176 = a176 * a108;
  a211 = a211 + a176;
  a196 = a1 * a196;
  a196 = a196 * a82;
  a196 = a196 * a199;
  a196 = a196 * a80;
  a82 = a108 * a108;
  a196 = a196 * a82;
  a211 = a211 + a196;
  a201 = a1 * a201;
  a28 = a201 * a28;
  a28 = a28 * a199;
  a211 = a211 + a28;
  a205 = a205 * a80;
  a211 = a211 + a205;
  a222 = a222 * a80;
  a211 = a211 + a222;
  a223 = a223 * a84;
  a211 = a211 + a223;
  a224 = a224 * a84;
  a211 = a211 + a224;
  a225 = a225 * a80;
  a211 = a211 + a225;
  a14 = a216 * a14;
  a211 = a211 - a14;
  a14 = a24 * a108;
  a14 = cd_splat(2.0) * a14;
  a225 = a14 * a213;
  a225 = a225 * a0;
  a211 = a211 - a225;
  a225 = a213 * a0;
  a225 = a225 * a82;
  a211 = a211 - a225;
  a82 = a216 * a82;
  a225 = a212 * a82;
  a211 = a211 - a225;
  a14 = a216 * a14;
  a225 = a212 * a14;
  a211 = a211 - a225;
  a82 = a184 * a82;
  a211 = a211 - a82;
  a14 = a184 * a14;
  a211 = a211 - a14;
  a1 = a1 * a95;
  a211 = a211 - a1;
  a214 = a214 * a24;
  a211 = a211 + a214;
  a200 = a200 - a211;
  a69 = a69 * a76;
  a42 = a42 * a79;
  a69 = a69 - a42;
  a200 = a200 - a69;
  a198 = a198 * a200;
  a206 = a206 / a220;
  a201 = a201 * a98;
  a226 = a84 * a226;
  a201 = a201 + a226;
  a84 = a84 * a227;
  a201 = a201 + a84;
  a24 = a24 * a24;
  a0 = a0 * a24;
  a213 = a0 * a213;
  a201 = a201 + a213;
  a0 = a0 * a197;
  a201 = a201 - a0;
  a216 = a216 * a24;
  a212 = a212 * a216;
  a201 = a201 + a212;
  a184 = a184 * a216;
  a201 = a201 + a184;
  a201 = a201 - a1;
  a86 = a86 * a108;
  a201 = a201 + a86;
  a89 = a89 - a201;
  a4 = a4 * a76;
  a87 = a87 * a79;
  a4 = a4 - a87;
  a89 = a89 - a4;
  a4 = a206 * a89;
  a198 = a198 - a4;
  a203 = a203 + a198;
  a203 = a2 * a203;
  a99 = a99 + a203;
  res[0][16] = a99;
  a49 = cd_splat(2.0) * a49;
  a210 = a210 + a49;
  a64 = cd_splat(2.0) * a64;
  a210 = a210 + a64;
  a204 = a204 / a220;
  a204 = a204 * a89;
  a206 = a206 * a200;
  a204 = a204 - a206;
  a210 = a210 + a204;
  a2 = a2 * a210;
  a101 = a101 + a2;
  res[0][17] = a101;
}
static void three_arm_FFF_fmeas_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19;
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
  a5 = arg[0][12];
  a2 = a4 * a5;
  a15 = arg[0][13];
  a7 = a7 * a15;
  a2 = a2 + a7;
  a7 = arg[0][9];
  a16 = arg[0][11];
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
  a6 = arg[0][10];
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
  a18 = a8 + a13;
  a14 = a14 - a18;
  a14 = a0 * a14;
  a18 = arg[3][36];
  a3 = cd_vsin(a3);
  a15 = a15 * a3;
  a5 = cd_vsin(a5);
  a11 = a11 * a5;
  a15 = a15 + a11;
  a5 = arg[0][14];
  a3 = a15 * a5;
  a19 = arg[0][15];
  a11 = a11 * a19;
  a3 = a3 + a11;
  a2 = a9 * a2;
  a17 = a10 * a17;
  a2 = a2 + a17;
  a17 = a16 * a2;
  a17 = a7 - a17;
  a3 = a3 + a17;
  a3 = a18 * a3;
  a14 = a14 - a3;
  res[0][2] = a14;
  a14 = arg[3][22];
  a14 = a14 + a15;
  a2 = a4 + a2;
  a14 = a14 - a2;
  a0 = a0 * a14;
  a12 = a12 * a5;
  a1 = a1 * a19;
  a12 = a12 + a1;
  a13 = a16 * a13;
  a13 = a6 + a13;
  a12 = a12 - a13;
  a18 = a18 * a12;
  a0 = a0 + a18;
  res[0][3] = a0;
  a0 = arg[3][56];
  a18 = arg[3][42];
  a12 = arg[0][7];
  a13 = cd_vcos(a12);
  a1 = arg[3][44];
  a13 = a13 * a1;
  a19 = arg[0][8];
  a19 = a12 + a19;
  a5 = cd_vcos(a19);
  a14 = arg[3][45];
  a5 = a5 * a14;
  a13 = a13 + a5;
  a18 = a18 + a13;
  a2 = arg[3][54];
  a15 = a10 * a2;
  a3 = arg[3][55];
  a17 = a9 * a3;
  a15 = a15 - a17;
  a8 = a8 + a15;
  a18 = a18 - a8;
  a18 = a0 * a18;
  a8 = arg[3][57];
  a12 = cd_vsin(a12);
  a1 = a1 * a12;
  a19 = cd_vsin(a19);
  a14 = a14 * a19;
  a1 = a1 + a14;
  a19 = arg[0][16];
  a12 = a1 * a19;
  a17 = arg[0][17];
  a14 = a14 * a17;
  a12 = a12 + a14;
  a9 = a9 * a2;
  a10 = a10 * a3;
  a9 = a9 + a10;
  a10 = a16 * a9;
  a7 = a7 - a10;
  a12 = a12 + a7;
  a12 = a8 * a12;
  a18 = a18 - a12;
  res[0][4] = a18;
  a18 = arg[3][43];
  a18 = a18 + a1;
  a4 = a4 + a9;
  a18 = a18 - a4;
  a0 = a0 * a18;
  a13 = a13 * a19;
  a5 = a5 * a17;
  a13 = a13 + a5;
  a16 = a16 * a15;
  a6 = a6 + a16;
  a13 = a13 - a6;
  a8 = a8 * a13;
  a0 = a0 + a8;
  res[0][5] = a0;
}
static void three_arm_FFF_crecord_v(const cdv* const* arg, cdv* const* res)
{
  cdv a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11, a12, a13, a14, a15;
  cdv a16, a17, a18, a19, a20, a21, a22, a23, a24, a25, a26, a27, a28, a29, a30, a31;
  cdv a32, a33, a34, a35, a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  cdv a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59, a60, a61, a62, a63;
  cdv a64, a65, a66, a67, a68, a69, a70, a71, a72, a73, a74, a75, a76, a77, a78, a79;
  cdv a80, a81, a82;
  a0 = arg[0][3];
  res[0][0] = a0;
  a1 = arg[0][4];
  res[0][1] = a1;
  a2 = arg[0][5];
  res[0][2] = a2;
  a3 = arg[0][6];
  res[0][3] = a3;
  a4 = arg[0][7];
  res[0][4] = a4;
  a5 = arg[0][8];
  res[0][5] = a5;
  a6 = arg[0][0];
  res[0][6] = a6;
  a7 = arg[0][1];
  res[0][7] = a7;
  a8 = arg[0][2];
  res[0][8] = a8;
  a9 = arg[0][12];
  res[0][9] = a9;
  a10 = arg[0][13];
  res[0][10] = a10;
  a11 = arg[0][14];
  res[0][11] = a11;
  a12 = arg[0][15];
  res[0][12] = a12;
  a13 = arg[0][16];
  res[0][13] = a13;
  a14 = arg[0][17];
  res[0][14] = a14;
  a15 = arg[0][9];
  res[0][15] = a15;
  a16 = arg[0][10];
  res[0][16] = a16;
  a17 = arg[0][11];
  res[0][17] = a17;
  a18 = arg[4][14];
  a19 = arg[4][0];
  a20 = cd_vcos(a0);
  a21 = arg[4][2];
  a22 = a20 * a21;
  a1 = a0 + a1;
  a23 = cd_vcos(a1);
  a24 = arg[4][3];
  a25 = a23 * a24;
  a26 = a22 + a25;
  a27 = a19 + a26;
  a28 = cd_vcos(a8);
  a29 = arg[4][12];
  a30 = a28 * a29;
  a8 = cd_vsin(a8);
  a31 = arg[4][13];
  a32 = a8 * a31;
  a30 = a30 - a32;
  a32 = a6 + a30;
  a32 = a27 - a32;
  a33 = a18 * a32;
  a34 = arg[4][15];
  a0 = cd_vsin(a0);
  a35 = a21 * a0;
  a1 = cd_vsin(a1);
  a24 = a24 * a1;
  a36 = a35 + a24;
  a37 = a36 * a9;
  a24 = a24 * a10;
  a37 = a37 + a24;
  a29 = a8 * a29;
  a31 = a28 * a31;
  a29 = a29 + a31;
  a31 = a17 * a29;
  a31 = a15 - a31;
  a37 = a37 + a31;
  a37 = a34 * a37;
  a33 = a33 - a37;
  res[0][18] = a33;
  a37 = arg[4][1];
  a36 = a37 + a36;
  a31 = a7 + a29;
  a31 = a36 - a31;
  a24 = a18 * a31;
  a26 = a26 * a9;
  a25 = a25 * a10;
  a26 = a26 + a25;
  a25 = a17 * a30;
  a25 = a16 + a25;
  a26 = a26 - a25;
  a34 = a34 * a26;
  a24 = a24 + a34;
  res[0][19] = a24;
  a34 = arg[4][35];
  a26 = arg[4][21];
  a25 = cd_vcos(a2);
  a38 = arg[4][23];
  a39 = a25 * a38;
  a3 = a2 + a3;
  a40 = cd_vcos(a3);
  a41 = arg[4][24];
  a42 = a40 * a41;
  a43 = a39 + a42;
  a44 = a26 + a43;
  a45 = arg[4][33];
  a46 = a28 * a45;
  a47 = arg[4][34];
  a48 = a8 * a47;
  a46 = a46 - a48;
  a48 = a6 + a46;
  a48 = a44 - a48;
  a49 = a34 * a48;
  a50 = arg[4][36];
  a2 = cd_vsin(a2);
  a51 = a38 * a2;
  a3 = cd_vsin(a3);
  a41 = a41 * a3;
  a52 = a51 + a41;
  a53 = a52 * a11;
  a41 = a41 * a12;
  a53 = a53 + a41;
  a45 = a8 * a45;
  a47 = a28 * a47;
  a45 = a45 + a47;
  a47 = a17 * a45;
  a47 = a15 - a47;
  a53 = a53 + a47;
  a53 = a50 * a53;
  a49 = a49 - a53;
  res[0][20] = a49;
  a53 = arg[4][22];
  a52 = a53 + a52;
  a47 = a7 + a45;
  a47 = a52 - a47;
  a41 = a34 * a47;
  a43 = a43 * a11;
  a42 = a42 * a12;
  a43 = a43 + a42;
  a42 = a17 * a46;
  a42 = a16 + a42;
  a43 = a43 - a42;
  a50 = a50 * a43;
  a41 = a41 + a50;
  res[0][21] = a41;
  a50 = arg[4][56];
  a43 = arg[4][42];
  a42 = cd_vcos(a4);
  a54 = arg[4][44];
  a55 = a42 * a54;
  a5 = a4 + a5;
  a56 = cd_vcos(a5);
  a57 = arg[4][45];
  a58 = a56 * a57;
  a59 = a55 + a58;
  a60 = a43 + a59;
  a61 = arg[4][54];
  a62 = a28 * a61;
  a63 = arg[4][55];
  a64 = a8 * a63;
  a62 = a62 - a64;
  a64 = a6 + a62;
  a64 = a60 - a64;
  a65 = a50 * a64;
  a66 = arg[4][57];
  a4 = cd_vsin(a4);
  a67 = a54 * a4;
  a5 = cd_vsin(a5);
  a57 = a57 * a5;
  a68 = a67 + a57;
  a69 = a68 * a13;
  a57 = a57 * a14;
  a69 = a69 + a57;
  a61 = a8 * a61;
  a63 = a28 * a63;
  a61 = a61 + a63;
  a63 = a17 * a61;
  a63 = a15 - a63;
  a69 = a69 + a63;
  a69 = a66 * a69;
  a65 = a65 - a69;
  res[0][22] = a65;
  a69 = arg[4][43];
  a68 = a69 + a68;
  a63 = a7 + a61;
  a63 = a68 - a63;
  a57 = a50 * a63;
  a59 = a59 * a13;
  a58 = a58 * a14;
  a59 = a59 + a58;
  a58 = a17 * a62;
  a58 = a16 + a58;
  a59 = a59 - a58;
  a66 = a66 * a59;
  a57 = a57 + a66;
  res[0][23] = a57;
  a66 = a46 - a30;
  a59 = a66 * a66;
  a58 = a45 - a29;
  a70 = a58 * a58;
  a59 = a59 + a70;
  a59 = cd_vsqrt(a59);
  a66 = a66 / a59;
  a70 = a66 * a66;
  a58 = a58 / a59;
  a59 = a58 * a58;
  a71 = a70 + a59;
  a71 = a71 + a70;
  a71 = a71 + a59;
  a59 = a66 / a71;
  a30 = a62 - a30;
  a70 = a30 * a30;
  a29 = a61 - a29;
  a72 = a29 * a29;
  a70 = a70 + a72;
  a70 = cd_vsqrt(a70);
  a30 = a30 / a70;
  a72 = a30 * a66;
  a29 = a29 / a70;
  a70 = a29 * a58;
  a72 = a72 + a70;
  a72 = a72 / a71;
  a70 = a72 * a66;
  a73 = a30 * a30;
  a74 = a29 * a29;
  a75 = a73 + a74;
  a75 = a75 + a73;
  a75 = a75 + a74;
  a74 = a72 * a72;
  a74 = a74 * a71;
  a75 = a75 - a74;
  a74 = a70 / a75;
  a62 = a62 - a46;
  a46 = a62 * a62;
  a61 = a61 - a45;
  a45 = a61 * a61;
  a46 = a46 + a45;
  a46 = cd_vsqrt(a46);
  a62 = a62 / a46;
  a45 = a62 * a30;
  a61 = a61 / a46;
  a46 = a61 * a29;
  a45 = a45 + a46;
  a46 = a62 * a66;
  a73 = a61 * a58;
  a46 = a46 + a73;
  a46 = a46 / a71;
  a73 = a46 * a72;
  a73 = a73 * a71;
  a45 = a45 + a73;
  a45 = a45 / a75;
  a66 = a46 * a66;
  a73 = a45 * a70;
  a73 = a66 + a73;
  a73 = a73 - a62;
  a76 = a62 * a62;
  a77 = a61 * a61;
  a78 = a76 + a77;
  a78 = a78 + a76;
  a78 = a78 + a77;
  a77 = a46 * a46;
  a77 = a77 * a71;
  a76 = a45 * a45;
  a76 = a76 * a75;
  a77 = a77 + a76;
  a78 = a78 - a77;
  a73 = a73 / a78;
  a77 = a45 * a73;
  a74 = a74 + a77;
  a77 = a72 * a74;
  a76 = a46 * a73;
  a77 = a77 + a76;
  a77 = a59 + a77;
  a77 = a77 * a49;
  a70 = a70 - a30;
  a76 = a70 / a75;
  a70 = a45 * a70;
  a66 = a66 + a70;
  a66 = a66 / a78;
  a70 = a45 * a66;
  a76 = a76 + a70;
  a70 = a72 * a76;
  a79 = a46 * a66;
  a70 = a70 + a79;
  a59 = a59 + a70;
  a59 = a59 * a33;
  a71 = a58 / a71;
  a70 = a72 * a58;
  a79 = a70 - a29;
  a80 = a79 / a75;
  a58 = a46 * a58;
  a79 = a45 * a79;
  a79 = a58 + a79;
  a79 = a79 / a78;
  a81 = a45 * a79;
  a80 = a80 + a81;
  a81 = a72 * a80;
  a82 = a46 * a79;
  a81 = a81 + a82;
  a81 = a71 + a81;
  a81 = a81 * a24;
  a59 = a59 + a81;
  a77 = a77 - a59;
  a59 = a70 / a75;
  a70 = a45 * a70;
  a58 = a58 + a70;
  a58 = a58 - a61;
  a58 = a58 / a78;
  a70 = a45 * a58;
  a59 = a59 + a70;
  a70 = a72 * a59;
  a81 = a46 * a58;
  a70 = a70 + a81;
  a71 = a71 + a70;
  a71 = a71 * a41;
  a77 = a77 + a71;
  a71 = a30 / a75;
  a30 = a45 * a30;
  a62 = a62 - a30;
  a62 = a62 / a78;
  a30 = a45 * a62;
  a71 = a71 - a30;
  a30 = a72 * a71;
  a70 = a46 * a62;
  a30 = a30 - a70;
  a30 = a30 * a65;
  a77 = a77 - a30;
  a75 = a29 / a75;
  a29 = a45 * a29;
  a61 = a61 - a29;
  a61 = a61 / a78;
  a45 = a45 * a61;
  a75 = a75 - a45;
  a72 = a72 * a75;
  a46 = a46 * a61;
  a72 = a72 - a46;
  a72 = a72 * a57;
  a77 = a77 - a72;
  res[0][24] = a77;
  a76 = a76 * a33;
  a80 = a80 * a24;
  a76 = a76 + a80;
  a74 = a74 * a49;
  a76 = a76 - a74;
  a59 = a59 * a41;
  a76 = a76 - a59;
  a71 = a71 * a65;
  a76 = a76 + a71;
  a75 = a75 * a57;
  a76 = a76 + a75;
  res[0][25] = a76;
  a73 = a73 * a49;
  a66 = a66 * a33;
  a79 = a79 * a24;
  a66 = a66 + a79;
  a73 = a73 - a66;
  a58 = a58 * a41;
  a73 = a73 + a58;
  a62 = a62 * a65;
  a73 = a73 + a62;
  a61 = a61 * a57;
  a73 = a73 + a61;
  res[0][26] = a73;
  a73 = cd_splat(0.5);
  a61 = arg[4][63];
  a57 = a73 * a61;
  a62 = a15 * a15;
  a65 = a16 * a16;
  a62 = a62 + a65;
  a57 = a57 * a62;
  a62 = arg[4][64];
  a62 = a73 * a62;
  a65 = a17 * a17;
  a62 = a62 * a65;
  a57 = a57 + a62;
  a62 = arg[4][65];
  a65 = a62 * a6;
  a58 = arg[4][66];
  a41 = a58 * a7;
  a65 = a65 + a41;
  a61 = a61 * a65;
  a57 = a57 - a61;
  a61 = arg[4][6];
  a65 = a9 * a9;
  a41 = a73 * a65;
  a61 = a61 * a41;
  a66 = arg[4][7];
  a79 = a66 * a41;
  a61 = a61 + a79;
  a79 = a10 * a10;
  a24 = a73 * a79;
  a33 = a66 * a24;
  a61 = a61 + a33;
  a9 = a9 * a10;
  a66 = a66 * a9;
  a61 = a61 + a66;
  a66 = a35 * a65;
  a10 = arg[4][11];
  a33 = arg[4][5];
  a49 = a23 * a33;
  a76 = a10 * a49;
  a75 = a66 * a76;
  a61 = a61 + a75;
  a75 = arg[4][10];
  a71 = a33 * a1;
  a59 = a75 * a71;
  a66 = a66 * a59;
  a61 = a61 + a66;
  a66 = arg[4][8];
  a74 = a66 * a66;
  a80 = arg[4][4];
  a77 = a20 * a20;
  a72 = a80 * a77;
  a46 = a74 * a72;
  a46 = a46 * a41;
  a61 = a61 + a46;
  a46 = arg[4][9];
  a45 = a46 * a46;
  a72 = a72 * a45;
  a72 = a72 * a41;
  a61 = a61 + a72;
  a72 = a0 * a0;
  a78 = a80 * a72;
  a74 = a74 * a78;
  a74 = a74 * a41;
  a61 = a61 + a74;
  a45 = a45 * a78;
  a45 = a45 * a41;
  a61 = a61 + a45;
  a21 = a21 * a21;
  a21 = a21 * a33;
  a77 = a77 * a21;
  a77 = a77 * a41;
  a61 = a61 + a77;
  a72 = a72 * a21;
  a72 = a72 * a41;
  a61 = a61 + a72;
  a71 = a10 * a71;
  a72 = a22 * a65;
  a21 = a71 * a72;
  a61 = a61 - a21;
  a71 = a22 * a71;
  a71 = a71 * a9;
  a61 = a61 - a71;
  a49 = a75 * a49;
  a72 = a49 * a72;
  a61 = a61 + a72;
  a49 = a22 * a49;
  a49 = a49 * a9;
  a61 = a61 + a49;
  a76 = a35 * a76;
  a76 = a76 * a9;
  a61 = a61 + a76;
  a59 = a35 * a59;
  a59 = a59 * a9;
  a61 = a61 + a59;
  a59 = a75 * a75;
  a76 = a23 * a23;
  a76 = a76 * a33;
  a49 = a59 * a76;
  a72 = a49 * a41;
  a61 = a61 + a72;
  a72 = a49 * a24;
  a61 = a61 + a72;
  a49 = a49 * a9;
  a61 = a61 + a49;
  a49 = a10 * a10;
  a76 = a76 * a49;
  a72 = a76 * a41;
  a61 = a61 + a72;
  a72 = a76 * a24;
  a61 = a61 + a72;
  a76 = a76 * a9;
  a61 = a61 + a76;
  a76 = a1 * a1;
  a76 = a33 * a76;
  a59 = a59 * a76;
  a72 = a59 * a41;
  a61 = a61 + a72;
  a72 = a59 * a24;
  a61 = a61 + a72;
  a59 = a59 * a9;
  a61 = a61 + a59;
  a49 = a49 * a76;
  a41 = a49 * a41;
  a61 = a61 + a41;
  a24 = a49 * a24;
  a61 = a61 + a24;
  a49 = a49 * a9;
  a61 = a61 + a49;
  a49 = arg[4][19];
  a49 = a49 * a65;
  a65 = arg[4][20];
  a65 = a65 * a79;
  a49 = a49 + a65;
  a49 = a73 * a49;
  a61 = a61 + a49;
  a57 = a57 + a61;
  a61 = a46 * a62;
  a61 = a61 * a80;
  a61 = a61 * a0;
  a49 = a20 * a66;
  a49 = a49 * a62;
  a49 = a49 * a80;
  a20 = a20 * a46;
  a46 = a58 * a80;
  a20 = a20 * a46;
  a49 = a49 + a20;
  a20 = a62 * a33;
  a65 = a75 * a20;
  a65 = a23 * a65;
  a49 = a49 + a65;
  a65 = a58 * a33;
  a79 = a10 * a65;
  a23 = a23 * a79;
  a49 = a49 + a23;
  a61 = a61 - a49;
  a10 = a10 * a62;
  a10 = a10 * a33;
  a10 = a10 * a1;
  a61 = a61 + a10;
  a19 = a19 * a62;
  a10 = a80 * a19;
  a61 = a61 - a10;
  a37 = a37 * a58;
  a80 = a80 * a37;
  a61 = a61 - a80;
  a19 = a33 * a19;
  a61 = a61 - a19;
  a33 = a33 * a37;
  a61 = a61 - a33;
  a66 = a66 * a46;
  a0 = a0 * a66;
  a61 = a61 - a0;
  a75 = a75 * a65;
  a1 = a1 * a75;
  a61 = a61 - a1;
  a22 = a22 * a20;
  a61 = a61 - a22;
  a35 = a35 * a65;
  a61 = a61 - a35;
  a57 = a57 + a61;
  a18 = a73 * a18;
  a32 = a32 * a32;
  a31 = a31 * a31;
  a32 = a32 + a31;
  a18 = a18 * a32;
  a57 = a57 + a18;
  a18 = arg[4][27];
  a32 = a11 * a11;
  a31 = a73 * a32;
  a18 = a18 * a31;
  a61 = arg[4][28];
  a35 = a61 * a31;
  a18 = a18 + a35;
  a35 = a12 * a12;
  a65 = a73 * a35;
  a22 = a61 * a65;
  a18 = a18 + a22;
  a11 = a11 * a12;
  a61 = a61 * a11;
  a18 = a18 + a61;
  a61 = a51 * a32;
  a12 = arg[4][32];
  a22 = arg[4][26];
  a20 = a40 * a22;
  a1 = a12 * a20;
  a75 = a61 * a1;
  a18 = a18 + a75;
  a75 = arg[4][31];
  a0 = a22 * a3;
  a66 = a75 * a0;
  a61 = a61 * a66;
  a18 = a18 + a61;
  a61 = arg[4][29];
  a46 = a61 * a61;
  a33 = arg[4][25];
  a37 = a25 * a25;
  a19 = a33 * a37;
  a80 = a46 * a19;
  a80 = a80 * a31;
  a18 = a18 + a80;
  a80 = arg[4][30];
  a10 = a80 * a80;
  a19 = a19 * a10;
  a19 = a19 * a31;
  a18 = a18 + a19;
  a19 = a2 * a2;
  a49 = a33 * a19;
  a46 = a46 * a49;
  a46 = a46 * a31;
  a18 = a18 + a46;
  a10 = a10 * a49;
  a10 = a10 * a31;
  a18 = a18 + a10;
  a38 = a38 * a38;
  a38 = a38 * a22;
  a37 = a37 * a38;
  a37 = a37 * a31;
  a18 = a18 + a37;
  a19 = a19 * a38;
  a19 = a19 * a31;
  a18 = a18 + a19;
  a0 = a12 * a0;
  a19 = a39 * a32;
  a38 = a0 * a19;
  a18 = a18 - a38;
  a0 = a39 * a0;
  a0 = a0 * a11;
  a18 = a18 - a0;
  a20 = a75 * a20;
  a19 = a20 * a19;
  a18 = a18 + a19;
  a20 = a39 * a20;
  a20 = a20 * a11;
  a18 = a18 + a20;
  a1 = a51 * a1;
  a1 = a1 * a11;
  a18 = a18 + a1;
  a66 = a51 * a66;
  a66 = a66 * a11;
  a18 = a18 + a66;
  a66 = a75 * a75;
  a1 = a40 * a40;
  a1 = a1 * a22;
  a20 = a66 * a1;
  a19 = a20 * a31;
  a18 = a18 + a19;
  a19 = a20 * a65;
  a18 = a18 + a19;
  a20 = a20 * a11;
  a18 = a18 + a20;
  a20 = a12 * a12;
  a1 = a1 * a20;
  a19 = a1 * a31;
  a18 = a18 + a19;
  a19 = a1 * a65;
  a18 = a18 + a19;
  a1 = a1 * a11;
  a18 = a18 + a1;
  a1 = a3 * a3;
  a1 = a22 * a1;
  a66 = a66 * a1;
  a19 = a66 * a31;
  a18 = a18 + a19;
  a19 = a66 * a65;
  a18 = a18 + a19;
  a66 = a66 * a11;
  a18 = a18 + a66;
  a20 = a20 * a1;
  a31 = a20 * a31;
  a18 = a18 + a31;
  a65 = a20 * a65;
  a18 = a18 + a65;
  a20 = a20 * a11;
  a18 = a18 + a20;
  a20 = arg[4][40];
  a20 = a20 * a32;
  a32 = arg[4][41];
  a32 = a32 * a35;
  a20 = a20 + a32;
  a20 = a73 * a20;
  a18 = a18 + a20;
  a57 = a57 + a18;
  a18 = a80 * a62;
  a18 = a18 * a33;
  a18 = a18 * a2;
  a20 = a25 * a61;
  a20 = a20 * a62;
  a20 = a20 * a33;
  a25 = a25 * a80;
  a80 = a58 * a33;
  a25 = a25 * a80;
  a20 = a20 + a25;
  a25 = a62 * a22;
  a32 = a75 * a25;
  a32 = a40 * a32;
  a20 = a20 + a32;
  a32 = a58 * a22;
  a35 = a12 * a32;
  a40 = a40 * a35;
  a20 = a20 + a40;
  a18 = a18 - a20;
  a12 = a12 * a62;
  a12 = a12 * a22;
  a12 = a12 * a3;
  a18 = a18 + a12;
  a26 = a26 * a62;
  a12 = a33 * a26;
  a18 = a18 - a12;
  a53 = a53 * a58;
  a33 = a33 * a53;
  a18 = a18 - a33;
  a26 = a22 * a26;
  a18 = a18 - a26;
  a22 = a22 * a53;
  a18 = a18 - a22;
  a61 = a61 * a80;
  a2 = a2 * a61;
  a18 = a18 - a2;
  a75 = a75 * a32;
  a3 = a3 * a75;
  a18 = a18 - a3;
  a39 = a39 * a25;
  a18 = a18 - a39;
  a51 = a51 * a32;
  a18 = a18 - a51;
  a57 = a57 + a18;
  a34 = a73 * a34;
  a48 = a48 * a48;
  a47 = a47 * a47;
  a48 = a48 + a47;
  a34 = a34 * a48;
  a57 = a57 + a34;
  a34 = arg[4][48];
  a48 = a13 * a13;
  a47 = a73 * a48;
  a34 = a34 * a47;
  a18 = arg[4][49];
  a51 = a18 * a47;
  a34 = a34 + a51;
  a51 = a14 * a14;
  a32 = a73 * a51;
  a39 = a18 * a32;
  a34 = a34 + a39;
  a13 = a13 * a14;
  a18 = a18 * a13;
  a34 = a34 + a18;
  a18 = a67 * a48;
  a14 = arg[4][53];
  a39 = arg[4][47];
  a25 = a56 * a39;
  a3 = a14 * a25;
  a75 = a18 * a3;
  a34 = a34 + a75;
  a75 = arg[4][52];
  a2 = a39 * a5;
  a61 = a75 * a2;
  a18 = a18 * a61;
  a34 = a34 + a18;
  a18 = arg[4][50];
  a80 = a18 * a18;
  a22 = arg[4][46];
  a53 = a42 * a42;
  a26 = a22 * a53;
  a33 = a80 * a26;
  a33 = a33 * a47;
  a34 = a34 + a33;
  a33 = arg[4][51];
  a12 = a33 * a33;
  a26 = a26 * a12;
  a26 = a26 * a47;
  a34 = a34 + a26;
  a26 = a4 * a4;
  a20 = a22 * a26;
  a80 = a80 * a20;
  a80 = a80 * a47;
  a34 = a34 + a80;
  a12 = a12 * a20;
  a12 = a12 * a47;
  a34 = a34 + a12;
  a54 = a54 * a54;
  a54 = a54 * a39;
  a53 = a53 * a54;
  a53 = a53 * a47;
  a34 = a34 + a53;
  a26 = a26 * a54;
  a26 = a26 * a47;
  a34 = a34 + a26;
  a2 = a14 * a2;
  a26 = a55 * a48;
  a54 = a2 * a26;
  a34 = a34 - a54;
  a2 = a55 * a2;
  a2 = a2 * a13;
  a34 = a34 - a2;
  a25 = a75 * a25;
  a26 = a25 * a26;
  a34 = a34 + a26;
  a25 = a55 * a25;
  a25 = a25 * a13;
  a34 = a34 + a25;
  a3 = a67 * a3;
  a3 = a3 * a13;
  a34 = a34 + a3;
  a61 = a67 * a61;
  a61 = a61 * a13;
  a34 = a34 + a61;
  a61 = a75 * a75;
  a3 = a56 * a56;
  a3 = a3 * a39;
  a25 = a61 * a3;
  a26 = a25 * a47;
  a34 = a34 + a26;
  a26 = a25 * a32;
  a34 = a34 + a26;
  a25 = a25 * a13;
  a34 = a34 + a25;
  a25 = a14 * a14;
  a3 = a3 * a25;
  a26 = a3 * a47;
  a34 = a34 + a26;
  a26 = a3 * a32;
  a34 = a34 + a26;
  a3 = a3 * a13;
  a34 = a34 + a3;
  a3 = a5 * a5;
  a3 = a39 * a3;
  a61 = a61 * a3;
  a26 = a61 * a47;
  a34 = a34 + a26;
  a26 = a61 * a32;
  a34 = a34 + a26;
  a61 = a61 * a13;
  a34 = a34 + a61;
  a25 = a25 * a3;
  a47 = a25 * a47;
  a34 = a34 + a47;
  a32 = a25 * a32;
  a34 = a34 + a32;
  a25 = a25 * a13;
  a34 = a34 + a25;
  a25 = arg[4][61];
  a25 = a25 * a48;
  a48 = arg[4][62];
  a48 = a48 * a51;
  a25 = a25 + a48;
  a25 = a73 * a25;
  a34 = a34 + a25;
  a57 = a57 + a34;
  a34 = a33 * a62;
  a34 = a34 * a22;
  a34 = a34 * a4;
  a25 = a42 * a18;
  a25 = a25 * a62;
  a25 = a25 * a22;
  a42 = a42 * a33;
  a33 = a58 * a22;
  a42 = a42 * a33;
  a25 = a25 + a42;
  a42 = a62 * a39;
  a48 = a75 * a42;
  a48 = a56 * a48;
  a25 = a25 + a48;
  a48 = a58 * a39;
  a51 = a14 * a48;
  a56 = a56 * a51;
  a25 = a25 + a56;
  a34 = a34 - a25;
  a14 = a14 * a62;
  a14 = a14 * a39;
  a14 = a14 * a5;
  a34 = a34 + a14;
  a43 = a43 * a62;
  a62 = a22 * a43;
  a34 = a34 - a62;
  a69 = a69 * a58;
  a22 = a22 * a69;
  a34 = a34 - a22;
  a43 = a39 * a43;
  a34 = a34 - a43;
  a39 = a39 * a69;
  a34 = a34 - a39;
  a18 = a18 * a33;
  a4 = a4 * a18;
  a34 = a34 - a4;
  a75 = a75 * a48;
  a5 = a5 * a75;
  a34 = a34 - a5;
  a55 = a55 * a42;
  a34 = a34 - a55;
  a67 = a67 * a48;
  a34 = a34 - a67;
  a57 = a57 + a34;
  a73 = a73 * a50;
  a64 = a64 * a64;
  a63 = a63 * a63;
  a64 = a64 + a63;
  a73 = a73 * a64;
  a57 = a57 + a73;
  res[0][27] = a57;
  a57 = cd_splat(0.0);
  res[0][28] = a57;
  res[0][29] = a27;
  res[0][30] = a36;
  res[0][31] = a44;
  res[0][32] = a52;
  res[0][33] = a60;
  res[0][34] = a68;
  a68 = arg[5][0];
  a60 = arg[5][4];
  a52 = a28 * a60;
  a44 = arg[5][5];
  a36 = a8 * a44;
  a52 = a52 - a36;
  a6 = a6 + a52;
  a36 = arg[5][2];
  a36 = a6 - a36;
  a36 = a68 * a36;
  a27 = arg[5][1];
  a8 = a8 * a60;
  a28 = a28 * a44;
  a8 = a8 + a28;
  a7 = a7 + a8;
  a28 = arg[5][3];
  a28 = a7 - a28;
  a28 = a27 * a28;
  a36 = a36 + a28;
  a28 = -a36;
  a44 = cd_b2d(a57 < a28);
  a60 = arg[5][6];
  a60 = a60 * a36;
  a36 = arg[5][7];
  a8 = a17 * a8;
  a15 = a15 - a8;
  a15 = a68 * a15;
  a17 = a17 * a52;
  a16 = a16 + a17;
  a16 = a27 * a16;
  a15 = a15 + a16;
  a36 = a36 * a15;
  a60 = a60 + a36;
  a60 = -a60;
  a57 = cd_vfmax(a57, a60);
  a68 = a57 * a68;
  a68 = cd_vif0(a44, a68);
  res[0][35] = a68;
  a57 = a57 * a27;
  a44 = cd_vif0(a44, a57);
  res[0][36] = a44;
  res[0][37] = a6;
  res[0][38] = a7;
  res[0][39] = a28;
}
/* Lane kernels of three_arm_control_batch.c (linked into the same library). */
void three_arm_path_v(const cdv* const* arg, cdv* const* res);
void three_arm_wall_v(const cdv* const* arg, cdv* const* res);
/* ---------------------------------------------------------------------------------------------
 * Helpers shared by the time loops of three_arm_FFF, scalar and batch (template derive/templates/run_common.c).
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
#define three_arm_FFF_NA 3
#define three_arm_FFF_NQ 9
#define three_arm_FFF_NZ 9
#define three_arm_FFF_NY (2 * 9)
#define three_arm_FFF_NL 3
#define three_arm_FFF_NP 67

/* Record offsets (three_arm_FFF_R_<signal>) and metric indices (three_arm_FFF_M_<metric>), generated from the
 * one declaration in coopdyn.signals. */
#define three_arm_FFF_R_q 0
#define three_arm_FFF_R_qd 9
#define three_arm_FFF_R_f_grasp 18
#define three_arm_FFF_R_internal 24
#define three_arm_FFF_R_energy 27
#define three_arm_FFF_R_constraint_residual 28
#define three_arm_FFF_R_ee_pos 29
#define three_arm_FFF_R_f_contact 35
#define three_arm_FFF_R_contact_point 37
#define three_arm_FFF_R_penetration 39
#define three_arm_FFF_R_pose_des 40
#define three_arm_FFF_R_vel_des 43
#define three_arm_FFF_R_acc_des 46
#define three_arm_FFF_R_ee_pos_des 49
#define three_arm_FFF_R_internal_des 55
#define three_arm_FFF_R_tau_cmd 58
#define three_arm_FFF_R_tau 64
#define three_arm_FFF_R_saturated 70
#define three_arm_FFF_R_END 76
#define three_arm_FFF_M_pos_err_max 0
#define three_arm_FFF_M_pos_err_rms 1
#define three_arm_FFF_M_phi_err_max 2
#define three_arm_FFF_M_y_err_steady 3
#define three_arm_FFF_M_phi_err_steady 4
#define three_arm_FFF_M_ee_err_max 5
#define three_arm_FFF_M_ee_err_rms 6
#define three_arm_FFF_M_contact_force_peak 7
#define three_arm_FFF_M_contact_force_steady 8
#define three_arm_FFF_M_contact_start 9
#define three_arm_FFF_M_internal_err_max 10
#define three_arm_FFF_M_internal_err_rms 11
#define three_arm_FFF_M_internal_err_peak_time 12
#define three_arm_FFF_M_internal_err_max_post_impact 13
#define three_arm_FFF_M_err_max_inflection 14
#define three_arm_FFF_M_grasp_force_peak 15
#define three_arm_FFF_M_torque_peak 16
#define three_arm_FFF_M_saturation_time_max 17
#define three_arm_FFF_M_constraint_residual_max 18
#define three_arm_FFF_M_vel_err_steady_max 19
#define three_arm_FFF_M_omega_err_steady_max 20
#define three_arm_FFF_M_energy_max 21
#define three_arm_FFF_M_energy_final 22
#define three_arm_FFF_M_phi_err_rms 23
#define three_arm_FFF_M_pose_err_sq 24
#define three_arm_FFF_M_ee_err_sq 25
#define three_arm_FFF_M_internal_err_sq 26
#define three_arm_FFF_M_torque_sq 27
#define three_arm_FFF_M_contact_force_sq 28
#define three_arm_FFF_M_END 29

static const int three_arm_FFF_rigid[3] = {0, 0, 0};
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

static const int three_arm_FFF_arm_of[6] = {0, 0, 1, 1, 2, 2};     /* arm of each joint */
static const int three_arm_FFF_wrench_of[3] = {0, 2, 4};  /* offset of each arm's grasp wrench */

/* Status of a recovered state: 3 a rigid grasp point out of reach (s2 NaN), 2 a rigid arm within
 * sing_tol of its elbow singularity, 1 a non-finite coordinate, 0 fine; *bad = the arm. */
static long long three_arm_FFF_check_state(const casadi_real* q, const casadi_real* qd, const casadi_real* s2,
                                   casadi_real sing_tol, long long* bad)
{
  int i;
  for (i = 0; i < 3; ++i) {
    if (three_arm_FFF_rigid[i]) {
      if (s2[i] != s2[i]) { *bad = i; return 3; }
      if (fabs(s2[i]) < sing_tol) { *bad = i; return 2; }
    }
  }
  for (i = 0; i < 9; ++i)
    if (!isfinite(q[i]) || !isfinite(qd[i])) return 1;
  return 0;
}

/* A step that turned NaN: an RK4 stage left the workspace or met a singularity inside the step.
 * Blame the rigid arm nearest its elbow singularity if it is near one (|s2| < 0.05): status 2;
 * else status 1. */
static long long three_arm_FFF_blame_divergence(const casadi_real* s2, long long* bad)
{
  casadi_real best = 0.05;
  long long status = 1;
  int i;
  for (i = 0; i < 3; ++i)
    if (three_arm_FFF_rigid[i] && fabs(s2[i]) < best) { best = fabs(s2[i]); *bad = i; status = 2; }
  return status;
}

/* Summary metrics (manifest "metric_names", definitions: coopdyn.signals) accumulated over the
 * record rows of a controlled run; mpar = (settle, tail, t_end, t_inflection) in s, rho^2 of the
 * pose cost [m^2], the control period [s] (the weight of a control sample in the integral costs). */
typedef struct {
  casadi_real pe_max, pe_sq, phi_max, y_late, phi_late, ee_max, ee_sq, fc_max, fc_late, t_on;
  casadi_real ie_max, ie_sq, ie_t, ieq_max, infl, fg_max, tau_max, res_max, v_late, w_late, e_max, e_last, phi_sq;
  casadi_real j_pose, j_ee, j_int, j_tau, j_fc;  /* integral costs */
  casadi_real tau_arm[3];
  long long n, late, after, ieq_n, infl_n;
} three_arm_FFF_acc;

static void three_arm_FFF_acc_init(three_arm_FFF_acc* a)
{
  memset(a, 0, sizeof *a);
  a->t_on = NAN; a->ie_max = -1; a->ie_t = NAN; a->infl = -1; a->e_max = -INFINITY; a->e_last = NAN;
}

/* one record row (layout: manifest "record_layout") at time t */
static void three_arm_FFF_acc_row(three_arm_FFF_acc* a, const casadi_real* row0, casadi_real t, const casadi_real* mpar)
{
  enum { NA = 3, NQ = 9, NL = 3, NJ = 6, NF = 6, NC = 1 };  /* NC contact pairs */
  const casadi_real *mq = row0 + three_arm_FFF_R_q, *mqd = row0 + three_arm_FFF_R_qd, *mf = row0 + three_arm_FFF_R_f_grasp;
  const casadi_real *mt = row0 + three_arm_FFF_R_internal, *mres = row0 + three_arm_FFF_R_constraint_residual;
  const casadi_real *mee = row0 + three_arm_FFF_R_ee_pos, *mfc = row0 + three_arm_FFF_R_f_contact, *mpen = row0 + three_arm_FFF_R_penetration;
  const casadi_real *pose_des = row0 + three_arm_FFF_R_pose_des, *vel_des = row0 + three_arm_FFF_R_vel_des;
  const casadi_real *ee_des = row0 + three_arm_FFF_R_ee_pos_des, *t_des = row0 + three_arm_FFF_R_internal_des;
  const casadi_real *tau = row0 + three_arm_FFF_R_tau, energy = row0[three_arm_FFF_R_energy];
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
    const casadi_real* fi = mf + three_arm_FFF_wrench_of[i];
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
    if (fabs(tau[i]) > a->tau_arm[three_arm_FFF_arm_of[i]]) a->tau_arm[three_arm_FFF_arm_of[i]] = fabs(tau[i]);
  }
  if (*mres > a->res_max) a->res_max = *mres;
}

static void three_arm_FFF_acc_finish(const three_arm_FFF_acc* a, const casadi_real* sat_time, casadi_real* metrics)
{
  enum { NA = 3, NL = 3, NJ = 6 };
  casadi_real deg = 180.0 / M_PI, st = 0;
  int i;
  for (i = 0; i < NJ; ++i) if (sat_time[i] > st) st = sat_time[i];
#define M_(name) metrics[three_arm_FFF_M_##name]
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
  for (i = 0; i < NA; ++i) metrics[three_arm_FFF_M_END + i] = a->tau_arm[i], metrics[three_arm_FFF_M_END + NA + i] = 0;
  for (i = 0; i < NJ; ++i)
    if (sat_time[i] > metrics[three_arm_FFF_M_END + NA + three_arm_FFF_arm_of[i]]) metrics[three_arm_FFF_M_END + NA + three_arm_FFF_arm_of[i]] = sat_time[i];
}
/* ---------------------------------------------------------------------------------------------
 * Batch of controlled runs of three_arm_FFF with a control law (template derive/templates/batch_loop.c):
 * law->f_v is the law's lane kernel (its own library, compiled with the same lane count).
 * Members run CD_LANES at a time in lock-step, one per SIMD lane of the *_v kernels, and each
 * does exactly what three_arm_FFF_law_run does for it (same kernels printed over lanes, same helpers),
 * so its outputs equal a single run's bit for bit.
 * Member m's inputs are rows m of (member-major) y0 (NY), qref0 (NJ), p (NP), lp (law->nlp), sched (NSCH), task_data (ntask, all members
 * of one kind: runtime/tasks.py),
 * wp (NWP), w_ext (3), tau_max (NJ), measure (1), mpar (6); dt, n_steps, n_sub, every and
 * sing_tol are shared. Outputs per member m, as three_arm_FFF_law_run's: rec_t[m * rec_rows + r] and
 * rec[(m * rec_rows + r) * NREC + j] (rec NULL: nothing per sample), sat_time (NJ), y_final (NY),
 * info (4), metrics (NMET, or metrics NULL). A member that fails stops alone; the others go on.
 * sens: the sensitivities' hooks (cd_sens_v_t, run_common.c), NULL in a plain batch.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT int three_arm_FFF_law_batch(
    const cd_law_t* law, long long n_mem, const casadi_real* y0, const casadi_real* qref0, const casadi_real* p,
    const casadi_real* lp, const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* wp, const casadi_real* w_ext,
    const casadi_real* tau_max, const long long* measure, const casadi_real* mpar,
    casadi_real dt, long long n_steps, long long n_sub, long long every, casadi_real sing_tol,
    long long rec_rows, casadi_real* rec_t, casadi_real* rec, casadi_real* sat_time,
    casadi_real* y_final, long long* info, casadi_real* metrics, const cd_sens_v_t* sens)
{
  enum { W = CD_LANES, NA = 3, NJ = 6, NF = 6, NQ = 9, NY = 2 * 9, NL = 3, NBASE = 76, NPLANT = 40,
         NP = 67, NSCH = 8, NPP = 7, NWP = 8, NMET = 35 };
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
    three_arm_FFF_acc acc[W];
    for (l = 0; l < W; ++l) {
      long long m = m0 + l < n_mem ? m0 + l : n_mem - 1;  /* the last block's spare lanes repeat a member */
      mem[l] = m; active[l] = m0 + l < n_mem; n_active += active[l]; r[l] = 0;
      three_arm_FFF_acc_init(&acc[l]);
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
#define three_arm_FFF_FINISH(L, ST, BAD) do { \
      long long m_ = mem[L]; int i_; \
      for (i_ = 0; i_ < NY; ++i_) y_final[m_ * NY + i_] = y[i_][L]; \
      info[m_ * 4] = r[L]; info[m_ * 4 + 1] = (ST); info[m_ * 4 + 2] = (BAD); info[m_ * 4 + 3] = k; \
      if (metrics) three_arm_FFF_acc_finish(&acc[L], sat_time + m_ * NJ, metrics + m_ * NMET); \
      if (ST) ++n_failed; \
      active[L] = 0; --n_active; } while (0)
    for (k = 0; n_active > 0; ++k) {
      casadi_real t = (casadi_real)k * dt;
      tv = cd_splat(t);
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        casadi_real ql[NQ], qdl[NQ], s2l[NA];
        long long bad = -1, st;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
        st = three_arm_FFF_check_state(ql, qdl, s2l, sing_tol, &bad);
        if (st) three_arm_FFF_FINISH(l, st, bad);
      }
      if (!n_active) break;
      for (i = 0; i < NJ; ++i) qref[i] = q[i];
      if (k % n_sub == 0) {
        { const cdv* a[3] = {q + NJ, qd + NJ, WP}; cdv* o[4] = {wall_f, wall_w, wall_p, wall_d};
          three_arm_wall_v(a, o); }
        if (any_meas) {
          const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
          three_arm_FFF_fmeas_v(a, o);
          for (l = 0; l < W; ++l) if (!measure[mem[l]]) for (i = 0; i < NF; ++i) f_meas[i][l] = 0;
        } else {
          for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
        }
        if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; three_arm_path_v(a, o); }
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
          if (bad_cmd) { three_arm_FFF_FINISH(l, 1, -1); continue; }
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
        { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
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
          if (met_now) three_arm_FFF_acc_row(&acc[l], rw0, t, mpar + 6 * m);
        }
      }
      if (k == n_steps) {
        for (l = 0; l < W; ++l) if (active[l]) three_arm_FFF_FINISH(l, 0, -1);
        break;
      }
      for (l = 0; l < W; ++l)
        if (active[l]) for (i = 0; i < NJ; ++i) if (sat[i][l] > 0) sat_time[mem[l] * NJ + i] += dt;
      if (sens) {  /* the step and its tangents in one */
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv};
        sens->step(sens->ctx, m0, a, y_new);
      } else {
        const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o);
      }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NA];
          long long bad = -1, st;
          for (i = 0; i < NA; ++i) s2l[i] = s2[i][l];
          st = three_arm_FFF_blame_divergence(s2l, &bad);
          three_arm_FFF_FINISH(l, st, bad);
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
        }
      }
    }
#undef three_arm_FFF_FINISH
  }
  return (int)n_failed;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper context of three_arm_FFF (template derive/templates/stepper.h; coopdyn.Stepper mirrors it as a
 * ctypes.Structure, field for field). All arrays are member-major, owned by the caller (numpy):
 * n_mem members, each with NY = 18 minimal-state values, NR = 6 reference angles,
 * NQ = 9 coordinates, NS = 3 elbow sines, NT = 6 torques, 3 wrench values,
 * NP = 67 plant parameters and NWP = 8 wall parameters.
 * status[m]: 0 running; else frozen with 1 non-finite state, 2 elbow singularity, 3 grasp out of
 * reach (as three_arm_FFF_simulate), 5 non-finite commanded torque; bad[m] = the arm (0-based, -1 none);
 * k[m] = RK4 steps taken; t[m] = k[m] * dt.
 * ------------------------------------------------------------------------------------------- */
typedef struct {
  long long n_mem, n_sub, clip;
  casadi_real dt, sing_tol;
  casadi_real *t, *y, *qref, *q, *qd, *s2, *tau_in, *tau, *tau_max, *w_ext, *p, *wp;
  long long *status, *bad, *k;
} three_arm_FFF_stepper_t;

CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_sizes(long long* out)
{
  out[0] = sizeof(three_arm_FFF_stepper_t); out[1] = 18; out[2] = 6; out[3] = 9; out[4] = 3;
  out[5] = 6; out[6] = 67; out[7] = 8; out[8] = 42; out[9] = 40;
  return 10;
}
/* ---------------------------------------------------------------------------------------------
 * Stepper of three_arm_FFF over SIMD lanes (template derive/templates/stepper_batch.c): CD_LANES members
 * at a time through the lane kernels, each doing exactly what three_arm_FFF_stepper_step (stepper.c) does
 * for it, so a batch member equals a single stepper bit for bit. Spare lanes of the last block
 * repeat a member; frozen members ride along in their lanes and nothing of theirs is written.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_init_v(three_arm_FFF_stepper_t* c)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 3, NP = 67 };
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
    { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l) {
      long long m = mem[l], bad = -1, st;
      casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
      for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
      for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
      st = three_arm_FFF_check_state(ql, qdl, s2l, c->sing_tol, &bad);
      c->status[m] = st; c->bad[m] = bad; c->k[m] = 0; c->t[m] = 0;
      if (st) ++n_failed;
      else for (i = 0; i < NR; ++i) c->qref[m * NR + i] = ql[i];
    }
  }
  return n_failed;
}

CASADI_SYMBOL_EXPORT long long three_arm_FFF_stepper_step_v(three_arm_FFF_stepper_t* c, casadi_real* rec, long long advance)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NQ = 9, NS = 3, NT = 6, NP = 67,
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
      { const cdv* a[6] = {y, tau, WX, P, WP, &dtv}; cdv* o[1] = {y_new}; three_arm_FFF_cstep_v(a, o); }
      for (l = 0; l < W; ++l) {
        int bad_y = 0;
        if (!active[l]) continue;
        for (i = 0; i < NY; ++i) if (!isfinite(y_new[i][l])) bad_y = 1;
        if (bad_y) {
          casadi_real s2l[NS];
          for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
          st[l] = three_arm_FFF_blame_divergence(s2l, &bad[l]);
          active[l] = 0; --n_active;
        } else {
          for (i = 0; i < NY; ++i) y[i][l] = y_new[i][l];
          c->k[mem[l]] += 1;
        }
      }
      if (!n_active) break;
      { const cdv* a[3] = {y, qref, P}; cdv* o[3] = {q, qd, s2}; three_arm_FFF_state_v(a, o); }
      for (l = 0; l < W; ++l) {
        long long m = mem[l];
        casadi_real *ql = c->q + m * NQ, *qdl = c->qd + m * NQ, *s2l = c->s2 + m * NS;
        if (!active[l]) continue;
        for (i = 0; i < NQ; ++i) { ql[i] = q[i][l]; qdl[i] = qd[i][l]; }
        for (i = 0; i < NS; ++i) s2l[i] = s2[i][l];
        st[l] = three_arm_FFF_check_state(ql, qdl, s2l, c->sing_tol, &bad[l]);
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

/* As three_arm_FFF_stepper_observe, over lanes. */
CASADI_SYMBOL_EXPORT void three_arm_FFF_stepper_observe_v(three_arm_FFF_stepper_t* c, casadi_real* rows)
{
  enum { W = CD_LANES, NY = 18, NR = 6, NT = 6, NP = 67, NWP = 8, NROW = 40 };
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
    { const cdv* a[6] = {y, qref, tau, WX, P, WP}; cdv* o[1] = {row}; three_arm_FFF_crecord_v(a, o); }
    for (l = 0; l < W && m0 + l < c->n_mem; ++l)
      for (i = 0; i < NROW; ++i) rows[(m0 + l) * NROW + i] = row[i][l];
  }
}
/* ---------------------------------------------------------------------------------------------
 * Control sample of a control law for every running member of a three_arm_FFF stepper, over SIMD lanes
 * (template derive/templates/stepper_law_batch.c; coopdyn.envs' vector environment). What the
 * controlled-run loop (templates/control_loop.c) computes at a control sample, for each member at
 * its own time t[m]: the wall's wrench at (q, qd), if measure the grasp forces under the torques
 * still applied (three_arm_FFF_fmeas), the path (three_arm_path) and the law's lane kernel law->f_v. lp (law->nlp),
 * sched (NSCH), task_data (ntask) and q0 (NT) are shared; xs (n, NX) holds the law's states, member-major.
 * Outputs, member-major, written for running members only (status 0): law_tau (n, NT), xs_next
 * (n, NX), t_des (n, NL), ee_des (n, NEE), task (n, 9): the law's desired pose, velocity and
 * acceleration (its published targets, else the task's), as the controlled run records them.
 * ------------------------------------------------------------------------------------------- */
CASADI_SYMBOL_EXPORT void three_arm_FFF_law_sample_v(three_arm_FFF_stepper_t* c, const cd_law_t* law, long long measure, const casadi_real* lp,
    const casadi_real* sched, long long ntask, const casadi_real* task_data, const casadi_real* q0, const casadi_real* xs,
    casadi_real* law_tau, casadi_real* xs_next, casadi_real* t_des, casadi_real* ee_des, casadi_real* task_out)
{
  enum { W = CD_LANES, NY = 18, NQ = 9, NT = 6, NP = 67, NWP = 8, NL = 3,
         NF = 6, NEE = 2 * 3, NSCH = 8, NPP = 7 };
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
      three_arm_wall_v(a, o); }
    if (measure) {
      const cdv* a[5] = {y, tau, WX, P, WP}; cdv* o[1] = {f_meas};
      three_arm_FFF_fmeas_v(a, o);
    } else {
      for (i = 0; i < NF; ++i) f_meas[i] = cd_splat(0.0);
    }
    if (s_curve) { const cdv* a[2] = {&tv, PP}; cdv* o[3] = {task, task + 3, task + 6}; three_arm_path_v(a, o); }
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

CASADI_SYMBOL_EXPORT int three_arm_FFF_batch_lanes(void) { return CD_LANES; }
