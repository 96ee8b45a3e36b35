/* A write-failing shim for the fault-injection tests (LD_PRELOAD): it fails the I/O of the files
 * whose names end in ".tmp" (the run files' temporaries) as a full or failing disk would.
 *   SF_FAULT_WRITE_BUDGET=N  writes to such files succeed for N bytes in all, then fail
 *   SF_FAULT_ERRNO=NAME      the error: ENOSPC (default), EIO or EDQUOT
 *   SF_FAULT_FSYNC=1         fsync of such files fails (with SF_FAULT_ERRNO)
 *   SF_FAULT_RENAME=1        renaming such a file fails with EACCES
 *   SF_FAULT_MATCH=TEXT      only the temporaries whose path contains TEXT are failed
 * Everything else passes through to the C library. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

static unsigned char watched[4096];
static long long spent;

static int ends_with_tmp(const char *path)
{
  const size_t n = strlen(path);
  const char *match = getenv("SF_FAULT_MATCH");
  return n >= 4 && strcmp(path + n - 4, ".tmp") == 0 && (!match || strstr(path, match));
}

static int fault_errno(void)
{
  const char *name = getenv("SF_FAULT_ERRNO");
  if (name && strcmp(name, "EIO") == 0) return EIO;
  if (name && strcmp(name, "EDQUOT") == 0) return EDQUOT;
  return ENOSPC;
}

static int track(int fd, const char *path)
{
  if (fd >= 0 && fd < (int)sizeof watched) watched[fd] = (unsigned char)ends_with_tmp(path);
  return fd;
}

static int opened(const char *name, const char *path, int flags, va_list ap)
{
  int (*real)(const char *, int, ...) = (int (*)(const char *, int, ...))dlsym(RTLD_NEXT, name);
  const mode_t mode = (flags & O_CREAT) ? (mode_t)va_arg(ap, int) : 0;
  return track(real(path, flags, mode), path);
}

int open(const char *path, int flags, ...)
{
  va_list ap;
  va_start(ap, flags);
  const int fd = opened("open", path, flags, ap);
  va_end(ap);
  return fd;
}

int open64(const char *path, int flags, ...)
{
  va_list ap;
  va_start(ap, flags);
  const int fd = opened("open64", path, flags, ap);
  va_end(ap);
  return fd;
}

ssize_t write(int fd, const void *buf, size_t count)
{
  ssize_t (*real)(int, const void *, size_t) = (ssize_t (*)(int, const void *, size_t))dlsym(RTLD_NEXT, "write");
  const char *budget = getenv("SF_FAULT_WRITE_BUDGET");
  if (budget && fd >= 0 && fd < (int)sizeof watched && watched[fd]) {
    const long long left = atoll(budget) - spent;
    if (left <= 0) {
      errno = fault_errno();
      return -1;
    }
    if ((long long)count > left) count = (size_t)left; /* a short write, then the failure */
    spent += (long long)count;
  }
  return real(fd, buf, count);
}

int fsync(int fd)
{
  int (*real)(int) = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
  if (getenv("SF_FAULT_FSYNC") && fd >= 0 && fd < (int)sizeof watched && watched[fd]) {
    errno = fault_errno();
    return -1;
  }
  return real(fd);
}

int rename(const char *from, const char *to)
{
  int (*real)(const char *, const char *) = (int (*)(const char *, const char *))dlsym(RTLD_NEXT, "rename");
  if (getenv("SF_FAULT_RENAME") && ends_with_tmp(from)) {
    errno = EACCES;
    return -1;
  }
  return real(from, to);
}
