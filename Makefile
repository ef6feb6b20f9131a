# trackturn — turning resistance of skid-steered tracked vehicles.
#
#   make            build build/trackturn (installs missing Debian packages first)
#   make run        build and start on the built-in default scenario
#   make test       unit tests (plain and ASan+UBSan), golden batch tests, screen tests
#   make bench      model and UI timings
#   make fuzz       bounded libFuzzer run of the preset parser (clang)
#   make install    PREFIX=/usr/local DESTDIR=
#   make clean

PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
DATADIR  = $(PREFIX)/share/trackturn
MANDIR   = $(PREFIX)/share/man/man1

CC      ?= cc
VERSION  = 0.1.0
WARN     = -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes \
           -Wpointer-arith -Wformat=2 -Werror
OPT     ?= -O2
CFLAGS  ?= $(OPT) -g
ALL_CFLAGS = -std=c17 -D_POSIX_C_SOURCE=200809L -D_XOPEN_SOURCE=700 -D_DEFAULT_SOURCE \
             -DTT_VERSION='"$(VERSION)"' -DTT_DATADIR='"$(DATADIR)"' \
             $(WARN) $(CFLAGS)

# Libraries, found with pkg-config once the packages are there (these are
# expanded when a recipe runs, i.e. after build/.deps has installed them).
PKG_CORE = gsl inih
PKG_TUI  = ncursesw readline
PKG_TEST = cmocka vterm
pkgcflags = $(filter-out -D_XOPEN_SOURCE=%,$(shell pkg-config --cflags $(1) 2>/dev/null))
pkglibs   = $(shell pkg-config --libs $(1) 2>/dev/null)

# Debian package of each pkg-config module; tools the tests use.
DEB_gsl      = libgsl-dev
DEB_inih     = libinih-dev
DEB_ncursesw = libncurses-dev
DEB_readline = libreadline-dev
DEB_cmocka   = libcmocka-dev
DEB_vterm    = libvterm-dev
TEST_TOOLS   = xmllint:libxml2-utils mandoc:mandoc

# ---- layers (docs/architecture.md) -----------------------------------------
# core < tui/fig < tui/batch < tui/app, each a static library. A layer's files
# are compiled seeing only its own headers and those of the layers below, and
# only tui/app (and tui/main.c) is compiled and linked with curses and
# readline: a curses or readline call below it breaks the link of the figure
# and batch tests, which link their own layer and the ones below, nothing more.
LAYERS    = core fig batch app
SRC_core  = $(sort $(wildcard core/*.c))
SRC_fig   = $(sort $(wildcard tui/fig/*.c))
SRC_batch = $(sort $(wildcard tui/batch/*.c))
SRC_app   = $(sort $(wildcard tui/app/*.c))
INC_core  = -Icore
INC_fig   = $(INC_core) -Itui/fig
INC_batch = $(INC_fig) -Itui/batch
INC_app   = $(INC_batch) -Itui/app
PKG_core  = $(PKG_CORE)
PKG_fig   = $(PKG_CORE)
PKG_batch = $(PKG_CORE)
PKG_app   = $(PKG_TUI) $(PKG_CORE)
# the libraries a program of a layer links, in link order
LIBS_core  = libtrackturn.a
LIBS_fig   = libtrackturn-fig.a $(LIBS_core)
LIBS_batch = libtrackturn-batch.a $(LIBS_fig)
LIBS_app   = libtrackturn-app.a $(LIBS_batch)
# the layer of a unit test (default core): it links that layer's libraries
TESTS_fig   = test_canvas test_figure test_svg
TESTS_batch = test_batch test_fieldcheck
TESTS_app   = test_tui_commands test_tui_form
test_layer  = $(or $(firstword $(foreach l,fig batch app,$(if $(filter $(1),$(TESTS_$(l))),$(l)))),core)

CORE_SRC = $(SRC_core)
UNIT_SRC = $(sort $(wildcard tests/unit/test_*.c))
SCREEN_SRC = $(sort $(wildcard tests/screen/*.c))

B = build
OBJ      = $(foreach l,$(LAYERS),$(SRC_$(l):%.c=$(B)/%.o)) $(B)/tui/main.o
UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)

A = build/asan
SAN = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
ASAN_OBJ      = $(foreach l,$(LAYERS),$(SRC_$(l):%.c=$(A)/%.o))
ASAN_UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(A)/tests/%)

$(B)/core/%.o $(A)/core/%.o: LAYER = core
$(B)/tui/fig/%.o $(A)/tui/fig/%.o: LAYER = fig
$(B)/tui/batch/%.o $(A)/tui/batch/%.o: LAYER = batch
$(B)/tui/app/%.o $(A)/tui/app/%.o $(B)/tui/main.o: LAYER = app

.PHONY: all run test unit-test asan-test valgrind-test golden-test screen-test bench fuzz install clean deps test-deps
.DELETE_ON_ERROR:

all: $(B)/trackturn

# ---- dependencies: install what pkg-config cannot find ---------------------
$(B)/.deps:
	@mkdir -p $(B)
	@missing=""; \
	command -v pkg-config >/dev/null 2>&1 || missing="pkg-config"; \
	for m in $(PKG_CORE) $(PKG_TUI) $(PKG_TEST); do \
	  pkg-config --exists $$m 2>/dev/null || case $$m in \
	    gsl) missing="$$missing $(DEB_gsl)";; inih) missing="$$missing $(DEB_inih)";; \
	    ncursesw) missing="$$missing $(DEB_ncursesw)";; readline) missing="$$missing $(DEB_readline)";; \
	    cmocka) missing="$$missing $(DEB_cmocka)";; vterm) missing="$$missing $(DEB_vterm)";; esac; \
	done; \
	for t in $(TEST_TOOLS); do command -v $${t%%:*} >/dev/null 2>&1 || missing="$$missing $${t#*:}"; done; \
	if [ -n "$$missing" ]; then \
	  echo "trackturn: installing missing Debian packages:$$missing"; \
	  if [ "$$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $$missing \
	    || { echo "trackturn: could not install:$$missing (install them and run make again)"; exit 1; }; \
	fi
	@touch $@

deps: $(B)/.deps

# ---- the program -----------------------------------------------------------
$(B)/%.o: %.c | $(B)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(INC_$(LAYER)) $(call pkgcflags,$(PKG_$(LAYER))) -MMD -MP -c $< -o $@

# one library per layer: build/libtrackturn.a (core), build/libtrackturn-fig.a, ...
define layer_lib
$(1)/$(firstword $(LIBS_$(2))): $(SRC_$(2):%.c=$(1)/%.o)
	@mkdir -p $(1)
	@rm -f $$@
	$$(AR) rcs $$@ $$^
endef
$(foreach l,$(LAYERS),$(eval $(call layer_lib,$(B),$(l)))$(eval $(call layer_lib,$(A),$(l))))

$(B)/trackturn: $(B)/tui/main.o $(addprefix $(B)/,$(LIBS_app))
	$(CC) $(ALL_CFLAGS) $^ -o $@ $(call pkglibs,$(PKG_app)) -lm

run: $(B)/trackturn
	./$(B)/trackturn

# ---- tests -----------------------------------------------------------------
# A unit test links the libraries of its layer (test_layer) and no more.
.SECONDEXPANSION:
$(B)/tests/%: tests/unit/%.c $$(addprefix $(B)/,$$(LIBS_$$(call test_layer,$$*)))
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(INC_$(call test_layer,$*)) $(call pkgcflags,cmocka) \
	  -DTT_SOURCE_DIR='"$(CURDIR)"' $< $(addprefix $(B)/,$(LIBS_$(call test_layer,$*))) -o $@ \
	  $(call pkglibs,cmocka $(PKG_$(call test_layer,$*))) -lm

$(A)/%.o: %.c | $(B)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(SAN) $(INC_$(LAYER)) $(call pkgcflags,$(PKG_$(LAYER))) -MMD -MP -c $< -o $@

$(A)/tests/%: tests/unit/%.c $$(addprefix $(A)/,$$(LIBS_$$(call test_layer,$$*)))
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) $(SAN) $(INC_$(call test_layer,$*)) $(call pkgcflags,cmocka) \
	  -DTT_SOURCE_DIR='"$(CURDIR)"' $< $(addprefix $(A)/,$(LIBS_$(call test_layer,$*))) -o $@ \
	  $(call pkglibs,cmocka $(PKG_$(call test_layer,$*))) -lm

$(B)/screen-test: $(SCREEN_SRC) $(B)/libtrackturn.a | $(B)/trackturn
	$(CC) $(ALL_CFLAGS) $(INC_core) $(call pkgcflags,vterm) $(SCREEN_SRC) $(B)/libtrackturn.a -o $@ \
	  $(call pkglibs,vterm $(PKG_CORE)) -lutil -lm

unit-test: $(UNIT_BIN)
	@sh tests/run-unit.sh plain $(UNIT_BIN)

asan-test: $(ASAN_UNIT_BIN)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  sh tests/run-unit.sh asan $(ASAN_UNIT_BIN)

valgrind-test: $(B)/trackturn $(UNIT_BIN)
	@sh tests/run-valgrind.sh $(B)

golden-test: $(B)/trackturn
	@if [ -x tests/golden/run.sh ]; then tests/golden/run.sh $(B)/trackturn; else echo "golden: 0 passed, 0 failed"; fi

screen-test: $(B)/trackturn $(if $(SCREEN_SRC),$(B)/screen-test)
	@if [ -n "$(SCREEN_SRC)" ]; then ./$(B)/screen-test ./$(B)/trackturn; else echo "screen: 0 passed, 0 failed"; fi

test: $(B)/.deps
	@{ $(MAKE) --no-print-directory -k unit-test asan-test valgrind-test golden-test screen-test; \
	   echo $$? > $(B)/test-rc; } 2>&1 | tee $(B)/test-log; \
	  sh tests/summarise.sh $(B)/test-log "$$(cat $(B)/test-rc)"

# ---- benchmark -------------------------------------------------------------
$(B)/bench: tests/bench/bench.c $(B)/libtrackturn.a
	@mkdir -p $(B)
	$(CC) $(ALL_CFLAGS) $(INC_core) $< $(B)/libtrackturn.a -o $@ $(call pkglibs,$(PKG_CORE)) -lm

bench: $(B)/bench $(B)/trackturn
	./$(B)/bench
	@if [ -x tests/bench/ui-bench.sh ]; then tests/bench/ui-bench.sh ./$(B)/trackturn; fi

# ---- fuzzing (clang + libFuzzer) -------------------------------------------
FUZZ_SECONDS ?= 60
$(B)/fuzz-preset: tests/fuzz/fuzz_preset.c $(CORE_SRC) | $(B)/.deps
	@mkdir -p $(B)
	clang -std=c17 -g -O1 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Icore \
	  -fsanitize=fuzzer,address,undefined $^ -o $@ $(call pkglibs,$(PKG_CORE)) -lm

fuzz: $(B)/fuzz-preset
	@mkdir -p $(B)/fuzz-corpus
	./$(B)/fuzz-preset -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -timeout=5 \
	  -rss_limit_mb=1024 $(B)/fuzz-corpus presets

# ---- install ---------------------------------------------------------------
install: $(B)/trackturn
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(DATADIR)/presets $(DESTDIR)$(MANDIR)
	install -m 755 $(B)/trackturn $(DESTDIR)$(BINDIR)/trackturn
	install -m 644 presets/*.ini $(DESTDIR)$(DATADIR)/presets/
	if [ -f docs/trackturn.1 ]; then install -m 644 docs/trackturn.1 $(DESTDIR)$(MANDIR)/trackturn.1; fi

clean:
	rm -rf $(B)

-include $(OBJ:.o=.d) $(ASAN_OBJ:.o=.d)
