# One non-recursive Makefile for the library, tools, tests, man pages and examples.
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/lib -I$(top_srcdir)/bin $(GSL_CFLAGS) $(FFTW3_CFLAGS)
AM_CFLAGS = $(AJ_CFLAGS)

# ---------------------------------------------------------------- library
lib_LTLIBRARIES = lib/libasymjoint.la
include_HEADERS = lib/asymjoint.h
lib_libasymjoint_la_SOURCES = \
	lib/internal.h lib/drive.h lib/spectrum.h \
	lib/status.c lib/params.c lib/dimensional.c lib/drive.c lib/model.c lib/equilibrium.c \
	lib/linear.c lib/step.c lib/spectrum.c lib/response.c \
	lib/sim.h lib/simulate.c lib/rosenbrock.c lib/steady.c lib/hb.c lib/relax.c lib/window.h lib/window.c lib/point.c lib/lu.h lib/lu.c lib/continuation.c \
	lib/axis.c lib/map.c
lib_libasymjoint_la_CFLAGS = $(AM_CFLAGS) $(OPENMP_CFLAGS)
lib_libasymjoint_la_LIBADD = $(GSL_LIBS) $(FFTW3_LIBS) -lm
lib_libasymjoint_la_LDFLAGS = -version-info 0:0:0 -no-undefined $(OPENMP_CFLAGS) \
	-export-symbols-regex '^aj_[a-z]'
pkgconfig_DATA = asymjoint.pc

# ------------------------------------------------------------------ tools
noinst_LIBRARIES = bin/libcli.a
bin_libcli_a_SOURCES = bin/cli.c bin/cli.h bin/record.c
bin_PROGRAMS = bin/aj-linear bin/aj-bode bin/aj-sweep bin/aj-sim bin/aj-relax bin/aj-map \
	bin/aj-dimless
LDADD = bin/libcli.a lib/libasymjoint.la $(GSL_LIBS) -lm
bin_aj_linear_SOURCES = bin/aj-linear.c
bin_aj_bode_SOURCES = bin/aj-bode.c
bin_aj_sweep_SOURCES = bin/aj-sweep.c
bin_aj_sim_SOURCES = bin/aj-sim.c
bin_aj_relax_SOURCES = bin/aj-relax.c
bin_aj_dimless_SOURCES = bin/aj-dimless.c
bin_aj_map_SOURCES = bin/aj-map.c bin/map-merge.c bin/map-merge.h
if HAVE_MPI
# rank 0 orders rows with the library's window (its aj__ symbols are not
# exported, so the tool compiles its own copy)
bin_aj_map_SOURCES += bin/map-mpi.c bin/map-mpi.h lib/window.c lib/window.h
bin_aj_map_CFLAGS = $(AM_CFLAGS) $(MPI_CFLAGS)
bin_aj_map_LDADD = $(LDADD) $(MPI_LIBS)
endif

dist_man_MANS = man/aj-linear.1 man/aj-bode.1 man/aj-sim.1 man/aj-sweep.1 \
	man/aj-relax.1 man/aj-map.1 man/aj-dimless.1 \
	man/libasymjoint.3 man/asymjoint.7

# ------------------------------------------------------------------ tests
check_LIBRARIES = tests/libtap.a
tests_libtap_a_SOURCES = tests/tap.c tests/tap.h tests/multipliers.h
TEST_LDADD = tests/libtap.a lib/libasymjoint.la $(GSL_LIBS) $(FFTW3_LIBS) -lm
lib_tests = tests/t-params tests/t-model tests/t-equilibrium tests/t-linear \
	tests/t-spectrum tests/t-response tests/t-simulate tests/t-steady \
	tests/t-relax tests/t-map tests/t-shooting tests/t-hb tests/t-cont tests/t-dimless tests/t-step tests/t-window tests/t-lu \
	tests/t-point tests/t-physical tests/t-spin tests/t-subharmonic
check_PROGRAMS = $(lib_tests) examples/minimal
tests_t_params_LDADD = $(TEST_LDADD)
tests_t_model_LDADD = $(TEST_LDADD)
tests_t_physical_LDADD = $(TEST_LDADD)
tests_t_equilibrium_LDADD = $(TEST_LDADD)
tests_t_linear_LDADD = $(TEST_LDADD)
tests_t_spectrum_LDADD = $(TEST_LDADD)
tests_t_response_LDADD = $(TEST_LDADD)
tests_t_simulate_LDADD = $(TEST_LDADD)
tests_t_steady_LDADD = $(TEST_LDADD)
tests_t_relax_LDADD = $(TEST_LDADD)
tests_t_step_LDADD = $(TEST_LDADD)
tests_t_point_LDADD = $(TEST_LDADD)
tests_t_map_LDADD = $(TEST_LDADD)
tests_t_shooting_LDADD = $(TEST_LDADD)
tests_t_hb_LDADD = $(TEST_LDADD)
tests_t_cont_LDADD = $(TEST_LDADD)
tests_t_dimless_LDADD = $(TEST_LDADD)
tests_t_spin_LDADD = $(TEST_LDADD)
tests_t_subharmonic_LDADD = $(TEST_LDADD)
# the window's aj__ functions are not exported: the test compiles its own
tests_t_lu_SOURCES = tests/t-lu.c lib/lu.c lib/lu.h lib/status.c
tests_t_lu_CFLAGS = $(AM_CFLAGS) $(OPENMP_CFLAGS)
tests_t_lu_LDADD = tests/libtap.a $(GSL_LIBS) -lm $(OPENMP_CFLAGS)
tests_t_window_SOURCES = tests/t-window.c lib/window.c lib/window.h
tests_t_window_CFLAGS = $(AM_CFLAGS) $(OPENMP_CFLAGS)
tests_t_window_LDADD = tests/libtap.a $(OPENMP_CFLAGS)
examples_minimal_LDADD = lib/libasymjoint.la $(GSL_LIBS) -lm

# ------------------------------------------------------------- fuzz targets
# With --enable-fuzzing they link with libFuzzer (make fuzz-smoke); otherwise
# make check builds them with replay.c and runs them on the committed corpus
# and the regression inputs (tests/fuzz-replay.sh).
fuzz_targets = fuzz/fuzz-options fuzz/fuzz-axis fuzz/fuzz-params
fuzz_fuzz_options_SOURCES = fuzz/fuzz-options.c fuzz/fuzz.h
fuzz_fuzz_axis_SOURCES = fuzz/fuzz-axis.c fuzz/fuzz.h
fuzz_fuzz_params_SOURCES = fuzz/fuzz-params.c fuzz/fuzz.h
if FUZZING
noinst_PROGRAMS = $(fuzz_targets)
fuzz_fuzz_options_SOURCES += fuzz/fuzz-init.c
fuzz_fuzz_axis_SOURCES += fuzz/fuzz-init.c
fuzz_fuzz_params_SOURCES += fuzz/fuzz-init.c
fuzz_fuzz_options_LDFLAGS = -fsanitize=fuzzer
fuzz_fuzz_axis_LDFLAGS = -fsanitize=fuzzer
fuzz_fuzz_params_LDFLAGS = -fsanitize=fuzzer
else
check_PROGRAMS += $(fuzz_targets)
fuzz_fuzz_options_SOURCES += fuzz/replay.c
fuzz_fuzz_axis_SOURCES += fuzz/replay.c
fuzz_fuzz_params_SOURCES += fuzz/replay.c
endif
EXTRA_DIST_FUZZ = fuzz/corpus fuzz/regressions fuzz/fuzz-init.c fuzz/replay.c

# A short fuzzing run of every target from the committed corpus (CI runs it
# in a --enable-fuzzing build); a crash input is kept in fuzz/crashes/.
FUZZ_SECONDS = 60
fuzz-smoke: $(fuzz_targets)
	@set -e; mkdir -p fuzz/crashes; \
	for t in options axis params; do \
	  work=fuzz/work-$$t; rm -rf $$work; mkdir -p $$work; \
	  cp $(top_srcdir)/fuzz/corpus/$$t/* $$work/; \
	  echo "fuzz-$$t: $(FUZZ_SECONDS) s"; \
	  if ./fuzz/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=2048 \
	       -max_len=512 -print_final_stats=1 -artifact_prefix=fuzz/crashes/$$t- \
	       $$work $(top_srcdir)/fuzz/regressions/$$t > fuzz/fuzz-$$t.log 2>&1; then \
	    grep -E '^(stat::number_of_executed_units|stat::new_units_added|stat::peak_rss_mb)' fuzz/fuzz-$$t.log | sed "s/^/  fuzz-$$t: /"; \
	  else \
	    tail -n 40 fuzz/fuzz-$$t.log; echo "fuzz-$$t: a crash, kept in fuzz/crashes/"; exit 1; \
	  fi; \
	done
.PHONY: fuzz-smoke

shell_tests = tests/cli-common.sh tests/cli-linear.sh tests/cli-bode.sh \
	tests/cli-sim.sh tests/cli-sweep.sh tests/cli-sweep-dir.sh tests/cli-relax.sh tests/cli-map.sh \
	tests/cli-resume.sh tests/cli-output.sh tests/cli-kill.sh tests/cli-export.sh tests/cli-step.sh tests/cli-format.sh tests/cli-cluster.sh tests/cli-dimless.sh tests/fuzz-replay.sh \
	tests/cli-threads.sh tests/cli-interrupt.sh \
	tests/valgrind.sh tests/cli-extreme.sh tests/cli-options.sh \
	tests/examples.sh tests/figures.sh tests/man-pages.sh tests/docs-cite.sh
# the run's identity (its header) and parameter files (--params)
shell_tests += tests/cli-identity.sh tests/cli-params.sh
# pull-only muscles and end stops through the tools
shell_tests += tests/cli-physical.sh
# the joint's range for steady states (--spin-limit)
shell_tests += tests/cli-spin.sh
# branches of periodic orbits (aj-sweep --continue)
shell_tests += tests/cli-continue.sh
# the AUTO-07p peer check of the frequency response (skipped without AUTO)
shell_tests += tests/peer-auto.sh
TESTS = $(lib_tests) $(shell_tests)
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
SH_LOG_COMPILER = $(SHELL)
AM_TESTS_ENVIRONMENT = top_srcdir='$(top_srcdir)'; top_builddir='$(top_builddir)'; \
	GNUPLOT='$(GNUPLOT)'; GROFF='$(GROFF)'; SANITIZED='$(enable_sanitizers)'; \
	export top_srcdir top_builddir GNUPLOT GROFF SANITIZED;

# ----------------------------------------------------------------- examples
# Installed under $(docdir)/examples, where the man pages point.
exampledir = $(docdir)/examples
dist_example_DATA = examples/bode.gp examples/sweep.gp examples/joints.gp examples/frc.gp examples/minimal.c
dist_example_SCRIPTS = examples/sweep.sh examples/slurm-map.sh examples/joints.sh examples/frc.sh
examplepaperdir = $(docdir)/examples/paper
dist_examplepaper_DATA = examples/paper/style.gp examples/paper/fig2.gp examples/paper/fig3.gp \
	examples/paper/fig4.gp
dist_examplepaper_SCRIPTS = examples/paper/render.sh examples/paper/claims.sh
# the readings of the model claims.sh compares, parameter files for --params
examplereadingsdir = $(docdir)/examples/paper/readings
dist_examplereadings_DATA = examples/paper/readings/default examples/paper/readings/printed \
	examples/paper/readings/gated examples/paper/readings/gated-tension-stops
# their test: every tool reads them; claims.sh's matrix parses
shell_tests += tests/claims.sh
dist_noinst_SCRIPTS = bench/run.sh
# per-point cost of harmonic balance against shooting and integration
# (make bench/hb-cost && bench/hb-cost); built by make check so that it
# keeps compiling, run by hand
check_PROGRAMS += bench/hb-cost
bench_hb_cost_SOURCES = bench/hb-cost.c
bench_hb_cost_LDADD = lib/libasymjoint.la $(GSL_LIBS) -lm
EXTRA_DIST = $(shell_tests) tests/lib.sh quickstart README.md $(EXTRA_DIST_FUZZ) doc \
	examples/peer/auto/joint.c examples/peer/auto/joint-ode.c examples/peer/auto/c.joint \
	examples/peer/auto/run.py

# The installed library, headers and pkg-config file, used as a user would.
installcheck-local:
	@mkdir -p installcheck.tmp
	PKG_CONFIG_PATH='$(DESTDIR)$(pkgconfigdir)' $(CC) -std=c11 -o installcheck.tmp/minimal \
	  $(top_srcdir)/examples/minimal.c \
	  `PKG_CONFIG_PATH='$(DESTDIR)$(pkgconfigdir)' $(PKG_CONFIG) --cflags --libs asymjoint` -lm
	LD_LIBRARY_PATH='$(DESTDIR)$(libdir)' ./installcheck.tmp/minimal > installcheck.tmp/out
	grep -q '^k 2002$$' installcheck.tmp/out
	@# the example of libasymjoint(3), as a reader copies it out of the page
	sed -n '/^\.SH EXAMPLES/,/^\.SH/{/^\.EX/,/^\.EE/p}' '$(DESTDIR)$(man3dir)/libasymjoint.3' \
	  | sed '/^\.E[XE]/d; s/\\e/\\/g; s/\\-/-/g' > installcheck.tmp/example.c
	PKG_CONFIG_PATH='$(DESTDIR)$(pkgconfigdir)' $(CC) -std=c11 -Wall -Wextra -Werror \
	  -o installcheck.tmp/example installcheck.tmp/example.c \
	  `PKG_CONFIG_PATH='$(DESTDIR)$(pkgconfigdir)' $(PKG_CONFIG) --cflags --libs asymjoint` -lm
	LD_LIBRARY_PATH='$(DESTDIR)$(libdir)' ./installcheck.tmp/example | grep -q '^k .* regime [0-3]$$'
	@# the examples the man pages name, installed where they say
	for f in bode.gp sweep.gp sweep.sh joints.sh frc.gp frc.sh slurm-map.sh minimal.c paper/claims.sh paper/fig4.gp paper/readings/gated-tension-stops; do \
	  test -f '$(DESTDIR)$(docdir)/examples/'$$f || { echo "not installed: examples/$$f"; exit 1; }; \
	done
	'$(DESTDIR)$(bindir)/aj-bode' --version > /dev/null
	rm -rf installcheck.tmp

CLEANFILES = tests/*.tmp
clean-local:
	-rm -rf tests/tmp.* installcheck.tmp

# The paper's figures (examples/paper/render.sh): N x N maps (N = 40 here;
# N=200 for publication), PNGs copied to doc/ for the README; and Fig. 4
# under the readings of examples/paper/claims.sh that hold most of its
# claims (doc/claims.txt's summary), as doc/fig4-READING.png.
N = 40
FIG4_READINGS = gated:mu_j=0.03 gated:mu_j=0.01
figures: all
	N=$(N) AJ_BIN=$(abs_top_builddir)/bin $(SHELL) $(top_srcdir)/examples/paper/render.sh out/paper
	cp out/paper/fig2.png out/paper/fig3.png out/paper/fig4.png $(top_srcdir)/doc/
	AJ_BIN=$(abs_top_builddir)/bin $(SHELL) $(top_srcdir)/examples/frc.sh out/frc
	cp out/frc/frc.png $(top_srcdir)/doc/
	for r in $(FIG4_READINGS); do \
	  name=`echo "$$r" | sed 's/[:=]/-/g'`; \
	  READING=$$r FIGS=fig4 N=$(N) AJ_BIN=$(abs_top_builddir)/bin \
	    $(SHELL) $(top_srcdir)/examples/paper/render.sh out/paper-$$name || exit 1; \
	  cp out/paper-$$name/fig4.png $(top_srcdir)/doc/fig4-$$name.png; \
	done
.PHONY: figures

# The speed benchmark (bench/run.sh): prints the table the README records.
bench: all
	AJ_BIN=$(abs_top_builddir)/bin $(SHELL) $(top_srcdir)/bench/run.sh
.PHONY: bench
