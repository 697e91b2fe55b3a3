/* record.c: where a tool's output goes and how it survives failure: -o's
   target (a regular file replaced in one rename, a device or FIFO written
   in place, a symlink followed), the FILE.part protocol of the record
   tools (--resume, one advisory lock per run, whole records per write),
   the signals that stop a run, and the cleanup every exit goes through. */
#include <config.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include <gsl/gsl_errno.h>
#include "cli.h"

/* The signals that stop a run (record tools) or remove a temporary. */
static const int stop_signals[] = { SIGINT, SIGTERM, SIGHUP };
#define NSTOP ((int) (sizeof stop_signals / sizeof stop_signals[0]))

static volatile sig_atomic_t stop_signal;
/* The temporary a signal must remove (non-record tools); NULL: none. */
static const char *volatile signal_tmp;

const volatile sig_atomic_t *
aj_cli_stop_flag (void)
{
  return &stop_signal;
}

static void
on_stop (int sig)
{
  stop_signal = sig;
}

/* Remove the temporary and die of the signal (the handler is reset to the
   default on entry; the raised signal is delivered when this returns). */
static void
on_kill (int sig)
{
  const char *tmp = signal_tmp;
  if (tmp)
    unlink (tmp);
  raise (sig);
}

/* Install HANDLER for the stop signals, except those the caller ignores
   (nohup, a batch system's trap): a signal ignored at start stays ignored,
   as with GNU tools. */
static void
catch_signals (void (*handler) (int))
{
  for (int i = 0; i < NSTOP; i++)
    {
      struct sigaction sa, old;
      if (sigaction (stop_signals[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN)
        continue;
      memset (&sa, 0, sizeof sa);
      sa.sa_handler = handler;
      sa.sa_flags = SA_RESETHAND;   /* a second signal kills at once */
      sigemptyset (&sa.sa_mask);
      sigaction (stop_signals[i], &sa, NULL);
    }
}

static void
block_signals (int block, sigset_t *saved)
{
  sigset_t set;
  sigemptyset (&set);
  for (int i = 0; i < NSTOP; i++)
    sigaddset (&set, stop_signals[i]);
  if (block)
    sigprocmask (SIG_BLOCK, &set, saved);
  else
    sigprocmask (SIG_SETMASK, saved, NULL);
}

void
aj_cli_cleanup (struct aj_cli *cli)
{
  if (cli->tmp_path)
    {
      remove (cli->tmp_path);
      signal_tmp = NULL;
    }
  if (cli->keep_part)
    {
      if (cli->out)
        fflush (cli->out);
      fprintf (stderr, "%s: the finished rows stay in %s\n", cli->prog, cli->part_path);
    }
}

/* PATH with its symbolic links followed to the name that a rename must
   replace (the link stays a link); that name may not exist (a dangling
   link).  NULL with errno on failure.  */
static char *
follow_links (const char *path)
{
  char *cur = strdup (path);
  for (int hops = 0; cur; hops++)
    {
      struct stat st;
      if (lstat (cur, &st) != 0 || !S_ISLNK (st.st_mode))
        return cur;             /* the target, or a missing name */
      if (hops == 40)
        {
          free (cur);
          errno = ELOOP;
          return NULL;
        }
      char link[PATH_MAX];
      ssize_t n = readlink (cur, link, sizeof link - 1);
      if (n < 0)
        {
          free (cur);
          return NULL;
        }
      link[n] = '\0';
      const char *slash = strrchr (cur, '/');
      size_t dir = link[0] == '/' || !slash ? 0 : (size_t) (slash - cur) + 1;
      char *next = malloc (dir + (size_t) n + 1);
      if (next)
        {
          memcpy (next, cur, dir);
          memcpy (next + dir, link, (size_t) n + 1);
        }
      free (cur);
      cur = next;
    }
  return NULL;
}

void
aj_cli_open_output (struct aj_cli *cli)
{
  cli->out_fd = -1;
  if (!cli->out_path)
    return;
  char *target = follow_links (cli->out_path);
  if (target == NULL)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->out_path);
  cli->target = target;
  struct stat st;
  int exists = stat (target, &st) == 0;
  if (exists && S_ISDIR (st.st_mode))
    aj_cli_usage_error (cli, "-o %s: is a directory", cli->out_path);
  if (exists && !S_ISREG (st.st_mode))
    {
      /* A device, FIFO or socket: written in place (a FIFO's open waits for
         its reader), never replaced. */
      if (cli->records && cli->resume)
        aj_cli_usage_error (cli, "--resume needs -o to name a regular file (%s is not one)",
                            cli->out_path);
      if ((cli->out_fd = open (target, O_WRONLY)) < 0)
        aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->out_path);
      cli->direct = 1;
      if (!cli->records && (cli->out = fdopen (cli->out_fd, "w")) == NULL)
        aj_cli_die (cli, GSL_ENOMEM, "opening the output");
      return;
    }
  if (cli->records)
    {
      size_t len = strlen (target) + 6;
      if ((cli->part_path = malloc (len)) == NULL)
        aj_cli_die (cli, GSL_ENOMEM, "allocating");
      snprintf (cli->part_path, len, "%s.part", target);
      return;
    }
  /* Write beside the target and rename at the end, so a failed run never
     leaves a half-written file under that name. */
  size_t len = strlen (target) + 16;
  if ((cli->tmp_path = malloc (len)) == NULL)
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  snprintf (cli->tmp_path, len, "%s.tmpXXXXXX", target);
  sigset_t saved;
  block_signals (1, &saved);    /* no kill between creating and guarding it */
  int fd = mkstemp (cli->tmp_path);
  if (fd >= 0)
    {
      signal_tmp = cli->tmp_path;
      catch_signals (on_kill);
    }
  block_signals (0, &saved);
  mode_t mask = umask (0);
  umask (mask);
  if (fd < 0)
    {
      free (cli->tmp_path);
      cli->tmp_path = NULL;
      aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->out_path);
    }
  if (fchmod (fd, 0666 & ~mask) != 0 || (cli->out = fdopen (fd, "w")) == NULL)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->out_path);
}

/* Read FILE.part for --resume without holding it (a 10^6-point map's is
   tens of MB): its first HEAD_LEN bytes into HEAD_SEEN, then the offset just
   past the last complete record (LINES newlines each) and their count;
   their text too when TEXT is not NULL.  0, or -1 with errno. */
static int
scan_part (int fd, size_t head_len, char *head_seen, size_t *seen_len, size_t lines,
           size_t *keep, size_t *records, FILE *text)
{
  char buf[65536];
  size_t pos = 0, nl = 0;
  ssize_t n;
  *seen_len = 0;
  while (*seen_len < head_len
         && (n = read (fd, head_seen + *seen_len, head_len - *seen_len)) != 0)
    {
      if (n < 0 && errno != EINTR)
        return -1;
      *seen_len += n > 0 ? (size_t) n : 0;
    }
  *keep = pos = *seen_len, *records = 0;
  if (*seen_len < head_len)
    return 0;
  while ((n = read (fd, buf, sizeof buf)) != 0)
    {
      if (n < 0 && errno == EINTR)
        continue;
      if (n < 0)
        return -1;
      size_t from = 0;
      for (size_t i = 0; i < (size_t) n; i++)
        if (buf[i] == '\n' && ++nl % lines == 0)
          {
            if (text)
              fwrite (buf + from, 1, i + 1 - from, text);
            from = i + 1;
            *keep = pos + i + 1, ++*records;
          }
      pos += (size_t) n;
    }
  return 0;
}

/* The line where A and B first differ, in each. */
static void
first_difference (const char *a, size_t alen, const char *b, size_t blen,
                  char *la, char *lb, size_t size)
{
  size_t i = 0, start = 0;
  while (i < alen && i < blen && a[i] == b[i])
    if (a[i++] == '\n')
      start = i;
  const char *text[2] = { a, b };
  size_t len[2] = { alen, blen };
  char *line[2] = { la, lb };
  for (int k = 0; k < 2; k++)
    {
      size_t end = start;
      while (end < len[k] && text[k][end] != '\n')
        end++;
      snprintf (line[k], size, "%.*s", (int) (end - start), text[k] + start);
    }
}

/* Take the advisory write lock on FD (FILE.part), held until the run ends:
   a second run on the same -o (a requeued job meeting its still-running
   original) is refused, naming the process that holds it. */
static void
lock_part (struct aj_cli *cli, int fd)
{
  struct flock lk = { .l_type = F_WRLCK, .l_whence = SEEK_SET, .l_start = 0, .l_len = 0 };
  if (fcntl (fd, F_SETLK, &lk) == 0)
    return;
  if (errno != EACCES && errno != EAGAIN)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "locking %s", cli->part_path);
  lk.l_type = F_WRLCK;
  long pid = fcntl (fd, F_GETLK, &lk) == 0 && lk.l_type != F_UNLCK ? (long) lk.l_pid : 0;
  close (fd);
  if (pid > 0)
    aj_cli_usage_error (cli, "%s is being written by process %ld (another run on this -o); "
                        "wait for it or stop it", cli->part_path, pid);
  aj_cli_usage_error (cli, "%s is being written by another run on this -o", cli->part_path);
}

/* FD still names PATH: it was not renamed or replaced before the lock. */
static int
still_named (int fd, const char *path)
{
  struct stat a, b;
  return fstat (fd, &a) == 0 && stat (path, &b) == 0 && a.st_dev == b.st_dev
         && a.st_ino == b.st_ino;
}

/* Open FILE.part for --resume, locked, and keep its complete records;
   -1 when there is none (start afresh).  Sets *HEAD_PRESENT when the whole
   header is already there. */
static int
resume_part (struct aj_cli *cli, size_t lines, int want_text, int *head_present)
{
  int fd;
  for (;;)
    {
      if ((fd = open (cli->part_path, O_RDWR)) < 0)
        {
          if (errno == ENOENT)
            return -1;
          aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->part_path);
        }
      lock_part (cli, fd);
      if (still_named (fd, cli->part_path))
        break;
      close (fd);               /* finished and renamed meanwhile: look again */
    }
  char *seen = malloc (cli->head_len + 1);
  size_t seen_len, keep, text_len;
  FILE *text = want_text ? open_memstream (&cli->resumed, &text_len) : NULL;
  if (seen == NULL || (want_text && text == NULL))
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  if (scan_part (fd, cli->head_len, seen, &seen_len, lines, &keep, &cli->records_done, text) != 0)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->part_path);
  if (text && fclose (text) != 0)
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  *head_present = seen_len == cli->head_len && memcmp (seen, cli->head, seen_len) == 0;
  if (!*head_present && memcmp (seen, cli->head, seen_len) == 0)
    keep = 0, cli->records_done = 0;  /* killed before its header was out */
  else if (!*head_present)
    {
      char mine[256], theirs[256];
      first_difference (cli->head, cli->head_len, seen, seen_len, mine, theirs, sizeof mine);
      free (seen);
      aj_cli_usage_error (cli, "--resume: %s was written by a different run "
                          "(it has '%s' where this run has '%s'); refusing to mix them",
                          cli->part_path, theirs, mine);
    }
  free (seen);
  /* Keep the complete records; drop a partial one left by a kill. */
  if (ftruncate (fd, (off_t) keep) != 0 || lseek (fd, 0, SEEK_END) < 0)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->part_path);
  if (!cli->quiet)
    fprintf (stderr, "%s: resuming %s after %zu complete rows\n", cli->prog,
             cli->part_path, cli->records_done);
  return fd;
}

/* Create FILE.part, locked.  An existing one holds an interrupted run's
   rows: never overwrite them unasked. */
static int
create_part (struct aj_cli *cli)
{
  int fd = open (cli->part_path, O_RDWR | O_CREAT | O_EXCL, 0666);
  if (fd < 0 && errno == EEXIST)
    {
      int old = open (cli->part_path, O_RDONLY);
      struct flock lk = { .l_type = F_WRLCK, .l_whence = SEEK_SET };
      if (old >= 0 && fcntl (old, F_GETLK, &lk) == 0 && lk.l_type != F_UNLCK)
        aj_cli_usage_error (cli, "%s is being written by process %ld (another run on this -o); "
                            "wait for it or stop it", cli->part_path, (long) lk.l_pid);
      aj_cli_usage_error (cli, "%s exists (an interrupted run?): continue it "
                          "with --resume, or remove it", cli->part_path);
    }
  if (fd < 0)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", cli->part_path);
  lock_part (cli, fd);
  return fd;
}

void
aj_cli_begin_records (struct aj_cli *cli, size_t lines, size_t record_bytes, int want_text)
{
  int head_present = 0, fd = -1;
  cli->records_done = 0;
  if (fclose (cli->out) != 0)
    aj_cli_die (cli, GSL_ENOMEM, "gathering the header");
  cli->out = stdout;
  if (cli->direct)
    fd = cli->out_fd;
  else if (cli->part_path)
    {
      if (cli->resume)
        fd = resume_part (cli, lines, want_text, &head_present);
      if (fd < 0)
        fd = create_part (cli);
      cli->keep_part = 1;
    }
  if (fd >= 0 && (cli->out = fdopen (fd, "w")) == NULL)
    aj_cli_die (cli, GSL_ENOMEM, "opening the output");
  /* One record per write(2): a record is never split in the file. */
  cli->rowbuf = malloc (record_bytes + 4096);
  if (cli->rowbuf == NULL)
    aj_cli_die (cli, GSL_ENOMEM, "allocating");
  setvbuf (cli->out, cli->rowbuf, _IOFBF, record_bytes + 4096);
  if (!head_present)
    {
      fwrite (cli->head, 1, cli->head_len, cli->out);
      if (fflush (cli->out) != 0 && !cli->write_errno)
        cli->write_errno = errno;
    }
  catch_signals (on_stop);
}

int
aj_cli_end_record (struct aj_cli *cli)
{
  if (fflush (cli->out) != 0 && !cli->write_errno)
    cli->write_errno = errno;
  return stop_signal;
}

void
aj_cli_interrupted (struct aj_cli *cli, int sig)
{
  aj_cli_progress_end (cli);
  int bad = cli->out == stdout ? fflush (stdout) != 0 : fclose (cli->out) != 0;
  if (cli->part_path)
    fprintf (stderr, "%s: interrupted; the finished rows are in %s%s: run the same "
             "command with --resume to continue\n", cli->prog, cli->part_path,
             bad ? " (but writing it failed)" : "");
  else
    fprintf (stderr, "%s: interrupted\n", cli->prog);
  signal (sig, SIG_DFL);
  raise (sig);
  aj_cli_exit (128 + sig);
}

int
aj_cli_finish (struct aj_cli *cli)
{
  int bad = ferror (cli->out);
  if (cli->part_path)
    {
      /* Complete: FILE.part becomes FILE in one step, while the lock is
         still held, so no other run can have appended to it. */
      bad |= fflush (cli->out) != 0;
      if (bad || rename (cli->part_path, cli->target) != 0)
        {
          bad = 1;
          fprintf (stderr, "%s: the finished rows stay in %s\n", cli->prog, cli->part_path);
        }
      bad |= fclose (cli->out) != 0;
      free (cli->part_path);
      cli->part_path = NULL;
      cli->keep_part = 0;
    }
  else
    /* stdout is closed too when it carries our record buffer (as gnulib's
       close_stdout does, which also catches a late write error). */
    bad |= cli->out == stdout && !cli->rowbuf ? fflush (stdout) != 0 : fclose (cli->out) != 0;
  free (cli->rowbuf);
  cli->rowbuf = NULL;
  free (cli->head);
  free (cli->resumed);
  cli->head = cli->resumed = NULL;
  if (cli->tmp_path)
    {
      if (bad || rename (cli->tmp_path, cli->target) != 0)
        {
          bad = 1;
          remove (cli->tmp_path);
        }
      signal_tmp = NULL;
      free (cli->tmp_path);
      cli->tmp_path = NULL;
    }
  free (cli->target);
  cli->target = NULL;
  if (bad)
    {
      fprintf (stderr, "%s: writing %s: %s\n", cli->prog,
               cli->out_path ? cli->out_path : "standard output",
               strerror (cli->write_errno ? cli->write_errno : errno));
      return AJ_EXIT_FAIL;
    }
  return AJ_EXIT_OK;
}
