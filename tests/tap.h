/* tap.h: a minimal Test Anything Protocol producer for the C tests. */
#ifndef AJ_TAP_H
#define AJ_TAP_H
void plan (int n);
int ok (int pass, const char *fmt, ...) __attribute__ ((format (printf, 2, 3)));
/* is_double: |got - want| <= tol; is_rel: |got - want| <= rel |want|. */
int is_double (double got, double want, double tol, const char *fmt, ...)
  __attribute__ ((format (printf, 4, 5)));
int is_rel (double got, double want, double rel, const char *fmt, ...)
  __attribute__ ((format (printf, 4, 5)));
void diag (const char *fmt, ...) __attribute__ ((format (printf, 1, 2)));
int exit_status (void);
#endif
