/* map-merge.c: aj-map --merge: join the shards of one run (--shard K/N)
   into the grid a serial run writes, byte for byte. */
#include <config.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "map-merge.h"

typedef struct
{
  const char *path;
  FILE *f;
  char *head;             /* the header without the shard line */
  size_t head_len;
  long k, n;              /* shard K/N */
  size_t nx, ny;          /* from the "# x =" and "# y =" lines */
} shard;

#define refuse(cli, ...) aj_cli_error (cli, AJ_EXIT_USAGE, 0, "--merge: " __VA_ARGS__)

static void __attribute__ ((noreturn))
io_error (struct aj_cli *cli, const char *path)
{
  if (errno)
    aj_cli_error (cli, AJ_EXIT_FAIL, errno, "%s", path);
  aj_cli_error (cli, AJ_EXIT_FAIL, 0, "%s: read error", path);
  abort ();                     /* not reached */
}

/* The N of an axis line "# x = NAME:MIN:MAX:N:SPACING". */
static size_t
axis_points (const char *line)
{
  const char *c = line;
  for (int colons = 0; colons < 3 && c; colons++)
    c = strchr (c, ':') ? strchr (c, ':') + 1 : NULL;
  return c ? strtoul (c, NULL, 10) : 0;
}

/* Read a shard's header: every '#' line up to its first row. */
static void
read_header (struct aj_cli *cli, shard *s)
{
  FILE *mem = open_memstream (&s->head, &s->head_len);
  char *line = NULL;
  size_t cap = 0;
  ssize_t len;
  int c;
  if (mem == NULL)
    io_error (cli, s->path);
  s->k = s->n = 0;
  while ((c = getc (s->f)) == '#')
    {
      ungetc (c, s->f);
      if ((len = getline (&line, &cap, s->f)) < 0)
        break;
      char tail;
      if (sscanf (line, "# shard = %ld/%ld%c", &s->k, &s->n, &tail) == 3 && tail == '\n')
        continue;
      if (strncmp (line, "# x = ", 6) == 0)
        s->nx = axis_points (line);
      if (strncmp (line, "# y = ", 6) == 0)
        s->ny = axis_points (line);
      fwrite (line, 1, (size_t) len, mem);
    }
  if (c != EOF)
    ungetc (c, s->f);
  free (line);
  if (ferror (s->f) || fclose (mem) != 0)
    io_error (cli, s->path);
  if (s->n < 1 || s->k < 1 || s->k > s->n)
    refuse (cli, "%s is not a shard of an aj-map run (no '# shard = K/N' line)", s->path);
  if (s->nx == 0 || s->ny == 0)
    refuse (cli, "%s has no grid in its header ('# x =' and '# y =' lines)", s->path);
}

/* Copy (OUT) or skip (OUT == NULL) one row: NX lines and the blank line
   ending it.  1: a row; 0: the end of the file; -1: anything else (a
   partial row, a line that is no row). */
static int
next_row (struct aj_cli *cli, shard *s, FILE *out)
{
  static char *line;
  static size_t cap;
  for (size_t i = 0; i <= s->nx; i++)
    {
      ssize_t len = getline (&line, &cap, s->f);
      if (len < 0)
        {
          if (ferror (s->f))
            io_error (cli, s->path);
          return i == 0 ? 0 : -1;
        }
      int blank = len == 1 && line[0] == '\n';
      if (line[len - 1] != '\n' || blank != (i == s->nx) || line[0] == '#')
        return -1;
      if (out)
        fwrite (line, 1, (size_t) len, out);
    }
  return 1;
}

/* Rows of a grid of NY rows that shard K/N holds. */
static size_t
shard_rows (size_t ny, long k, long n)
{
  return (size_t) k - 1 < ny ? (ny - (size_t) k) / (size_t) n + 1 : 0;
}

int
aj_map_merge (struct aj_cli *cli, int nfiles, char **files)
{
  if (nfiles < 1)
    refuse (cli, "name the shard files to join");
  shard *s = calloc ((size_t) nfiles, sizeof *s);
  if (s == NULL)
    io_error (cli, "allocating");
  for (int i = 0; i < nfiles; i++)
    {
      s[i].path = files[i];
      if ((s[i].f = fopen (files[i], "r")) == NULL)
        io_error (cli, files[i]);
      read_header (cli, &s[i]);
      if (s[i].head_len != s[0].head_len || memcmp (s[i].head, s[0].head, s[0].head_len) != 0)
        refuse (cli, "%s and %s are shards of different runs (their headers differ)",
                files[0], files[i]);
      if (s[i].n != s[0].n)
        refuse (cli, "%s is shard %ld/%ld but %s is %ld/%ld: they split the run differently",
                files[i], s[i].k, s[i].n, files[0], s[0].k, s[0].n);
      for (int j = 0; j < i; j++)
        if (s[j].k == s[i].k)
          refuse (cli, "%s and %s are both shard %ld/%ld", files[j], files[i], s[i].k, s[i].n);
    }
  long n = s[0].n;
  /* The shard holding each K, and every K present. */
  shard **by_k = calloc ((size_t) n, sizeof *by_k);
  if (by_k == NULL)
    io_error (cli, "allocating");
  for (int i = 0; i < nfiles; i++)
    by_k[s[i].k - 1] = &s[i];
  for (long k = 1; k <= n; k++)
    if (by_k[k - 1] == NULL)
      refuse (cli, "shard %ld/%ld is missing", k, n);
  /* Every shard complete, checked before a byte is written. */
  for (int i = 0; i < nfiles; i++)
    {
      long pos = ftell (s[i].f);
      size_t want = shard_rows (s[i].ny, s[i].k, n), have = 0;
      int more;
      while ((more = next_row (cli, &s[i], NULL)) > 0)
        have++;
      if (have < want)
        refuse (cli, "%s (shard %ld/%ld) has %zu complete rows of %zu: finish it with --resume",
                s[i].path, s[i].k, n, have, want);
      if (have > want || more != 0)
        refuse (cli, "%s (shard %ld/%ld) has %s after its last row (%zu rows)", s[i].path,
                s[i].k, n, more ? "text that is no row" : "more rows", want);
      if (pos < 0 || fseek (s[i].f, pos, SEEK_SET) != 0)
        io_error (cli, s[i].path);
    }
  fwrite (s[0].head, 1, s[0].head_len, cli->out);
  for (size_t iy = 0; iy < s[0].ny; iy++)
    next_row (cli, by_k[iy % (size_t) n], cli->out);
  for (int i = 0; i < nfiles; i++)
    fclose (s[i].f), free (s[i].head);
  free (by_k);
  free (s);
  return aj_cli_finish (cli);
}
