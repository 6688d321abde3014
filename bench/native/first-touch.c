// What fresh memory costs on this machine: the first write to 246 MB of new anonymous memory
// (a page fault per 4 KiB page), the same with MADV_HUGEPAGE, and a second write to memory
// already touched. Every parser in the browser benchmark writes its arrays into fresh memory,
// so this bounds them all (the benchmark's "floor" line is the same cost in the page).
// Built and run by scripts/bench.sh; measures, never fails.
#define _GNU_SOURCE
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

int main(void) {
  const size_t bytes = (size_t)246 << 20;
  const double pages = (double)bytes / 4096;
  for (int huge = 0; huge < 2; huge++) {
    char *p = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) {
      perror("mmap");
      return 0;
    }
    if (huge) madvise(p, bytes, MADV_HUGEPAGE);
    double t0 = now();
    memset(p, 1, bytes);
    double t1 = now();
    memset(p, 2, bytes);
    double t2 = now();
    printf("%-24s first write %.3f s (%.1f us per 4 KiB page), second write %.3f s (%.0fx faster)\n",
           huge ? "246 MB, MADV_HUGEPAGE:" : "246 MB, 4 KiB pages:", t1 - t0, (t1 - t0) / pages * 1e6,
           t2 - t1, (t1 - t0) / (t2 - t1));
    munmap(p, bytes);
  }
  return 0;
}
