/* Driver of scripts/bench_trig.sh: time the sine-and-cosine kernel symdyn writes into generated C (included
 * from trig_kernel.inc, extracted from an export) against glibc's sin and cos (one call each, which gcc -O2
 * fuses into sincos), for 6 and 7 angles (7 take 8 lanes). Angles are fresh each call (a pool of random
 * joint angles in [-pi, pi]); medians and minima over runs. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "trig_kernel.inc"

#define POOL 1024
static double pool[POOL][8];
volatile double sink;

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

static void libm_n(int n, const double *x, double *s, double *c) {
    int i;
    for (i = 0; i < n; i++) {
        s[i] = sin(x[i]);
        c[i] = cos(x[i]);
    }
}

/* ns per evaluation of n angles: the kernel (lanes = n rounded up to even) or libm */
static double run(int kernel, int n, long iters) {
    double s[8], c[8], acc = 0.0, t0 = now_ns();
    int lanes = n + n % 2;
    for (long it = 0; it < iters; it++) {
        const double *x = pool[it & (POOL - 1)];
        if (kernel)
            TRIG(lanes, x, s, c);
        else
            libm_n(n, x, s, c);
        acc += s[0] + c[n - 1];
    }
    sink = acc;
    return (now_ns() - t0) / (double)iters;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(int argc, char **argv) {
    long iters = argc > 1 ? atol(argv[1]) : 1000000;
    int runs = argc > 2 ? atoi(argv[2]) : 15, i, j;
    uint64_t z = 0x9E3779B97F4A7C15u;
    for (i = 0; i < POOL; i++)
        for (j = 0; j < 8; j++) {
            z += 0x9E3779B97F4A7C15u;
            pool[i][j] = 3.141592653589793 * (2.0 * (double)(z >> 11) * 0x1.0p-53 - 1.0);
        }
    printf("%-7s %-12s %12s %12s %12s %12s %9s\n", "angles", "", "kernel med", "kernel min", "libm med", "libm min", "speed-up");
    for (int n = 6; n <= 7; n++) {
        double k[64], l[64];
        if (runs > 64) runs = 64;
        run(1, n, iters / 10 + 1);
        run(0, n, iters / 10 + 1);
        for (int r = 0; r < runs; r++) {
            k[r] = run(1, n, iters);
            l[r] = run(0, n, iters);
        }
        qsort(k, (size_t)runs, sizeof *k, cmp);
        qsort(l, (size_t)runs, sizeof *l, cmp);
        printf("%-7d %-12s %9.1f ns %9.1f ns %9.1f ns %9.1f ns %8.2fx\n", n, n % 2 ? "(8 lanes)" : "(6 lanes)", k[runs / 2], k[0], l[runs / 2], l[0], l[runs / 2] / k[runs / 2]);
    }
    return 0;
}
