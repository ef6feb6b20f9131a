# trackturn — turning resistance of skid-steered tracked vehicles.
#
#   make            build build/trackturn (installs missing Debian packages first)
#   make run        build and start on the built-in default scenario
#   make test       unit tests (plain, ASan+UBSan, valgrind), golden batch tests, screen
#                   tests, the bash completion, install and uninstall
#   make bench      model and UI timings
#   make fuzz       bounded libFuzzer runs of the preset parser and the model (clang)
#   make install    PREFIX=/usr/local DESTDIR=   (make uninstall removes it again)
#   make deb        a Debian package in build/deb (dpkg-buildpackage, lintian)
#   make clean
#
# CC, CPPFLAGS, CFLAGS (default -O2 -g), LDFLAGS and LDLIBS are honoured and
# come after the project's own flags. Warnings are always on; -Werror only in
# the project's own test and CI builds (make test sets WERROR=-Werror), so a
# newer compiler's new warning does not stop a user's plain make.

PREFIX  ?= /usr/local
DESTDIR ?=
BINDIR   = $(PREFIX)/bin
DATADIR  = $(PREFIX)/share/trackturn
MANDIR   = $(PREFIX)/share/man/man1

BASHCOMPDIR = $(PREFIX)/share/bash-completion/completions

VERSION  = 0.1.0
# a warning option the compiler knows (clang has no -Wlogical-op)
cc_option = $(shell $(CC) -Werror $(1) -E -x c /dev/null -o /dev/null >/dev/null 2>&1 && echo $(1))
WARN    := -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes \
           -Wpointer-arith -Wformat=2 -Wwrite-strings -Wundef -Wmissing-declarations \
           -Wredundant-decls -Wold-style-definition -Wnull-dereference \
           $(call cc_option,-Wlogical-op)
WERROR  ?=
CFLAGS  ?= -O2 -g
TT_CPPFLAGS = -D_POSIX_C_SOURCE=200809L -D_XOPEN_SOURCE=700 -D_DEFAULT_SOURCE \
              -DTT_VERSION='"$(VERSION)"' -DTT_DATADIR='"$(DATADIR)"'
# the project's flags first, then the user's (a compile line puts the
# project's -I before all of it; links end with $(LDFLAGS) ... $(LDLIBS))
ALL_CFLAGS = -std=c17 $(TT_CPPFLAGS) $(CPPFLAGS) $(WARN) $(WERROR) $(CFLAGS)

# Libraries, found with pkg-config once the packages are there (these are
# expanded when a recipe runs, i.e. after build/.deps has installed them).
PKG_CORE = gsl inih
PKG_TUI  = ncursesw readline
pkgcflags = $(filter-out -D_XOPEN_SOURCE=%,$(shell pkg-config --cflags $(1) 2>/dev/null))
pkglibs   = $(shell pkg-config --libs $(1) 2>/dev/null)

# Debian packages, as CHECK=PACKAGE: CHECK is pc:MODULE (pkg-config), a
# command, or an absolute path. `make` installs the missing RUN_DEPS (what
# building and running needs), `make test` the missing TEST_DEPS too; each
# test step then fails, not skips, when its tool is absent.
# INSTALL_DEPS=no never calls apt-get (package builds: debian/control lists them).
RUN_DEPS  = pkg-config=pkg-config pc:gsl=libgsl-dev pc:inih=libinih-dev \
            pc:ncursesw=libncurses-dev pc:readline=libreadline-dev
TEST_DEPS = pc:cmocka=libcmocka-dev pc:vterm=libvterm-dev valgrind=valgrind \
            xmllint=libxml2-utils mandoc=mandoc gnuplot=gnuplot-nox python3=python3 \
            localedef=libc-bin /usr/share/i18n/locales/de_DE=locales \
            /usr/share/i18n/charmaps/UTF-8.gz=locales \
            /usr/share/bash-completion/bash_completion=bash-completion
# a C compiler too, when it is the default cc (a fresh Debian may lack one)
RUN_DEPS += $(if $(filter cc,$(CC)),cc=gcc)
INSTALL_DEPS ?= yes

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
TESTS_fig   = test_axis test_canvas test_figure test_svg
TESTS_batch = test_batch test_export test_fieldcheck test_textout test_explain
TESTS_app   = test_tui_commands test_tui_form test_tui_history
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

.PHONY: all run test unit-test asan-test valgrind-test golden-test screen-test completion-test \
        install-test bench fuzz install uninstall deb clean deps test-deps FORCE
.DELETE_ON_ERROR:

all: $(B)/trackturn

# ---- dependencies: install the Debian packages that are missing ------------
# $(call apt_install,SHELL-WORDS): apt-get install them (sudo unless root),
# saying so; with INSTALL_DEPS=no only say what is missing, and fail.
apt_install = \
	if [ "$(INSTALL_DEPS)" = no ]; then echo "trackturn: missing Debian packages: $(1)"; exit 1; fi; \
	echo "trackturn: installing missing Debian packages: $(1)"; \
	if [ "$$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	$$SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -q $(1) \
	  || { echo "trackturn: could not install: $(1) (install them and run make again)"; exit 1; }
# $(call install_missing,CHECK=PACKAGE...)
install_missing = missing=""; \
	for d in $(1); do c=$${d%%=*}; \
	  case $$c in pc:*) pkg-config --exists $${c\#pc:} 2>/dev/null;; /*) [ -e $$c ];; \
	    *) command -v $$c >/dev/null 2>&1;; esac || missing="$$missing $${d\#*=}"; \
	done; \
	missing=$$(printf '%s\n' $$missing | sort -u | tr '\n' ' '); \
	if [ -n "$${missing% }" ]; then $(call apt_install,$$missing); fi

# Checked again whenever the Makefile (and with it a list) changes.
$(B)/.deps: Makefile
	@mkdir -p $(B)
	@$(call install_missing,$(RUN_DEPS))
	@touch $@

$(B)/.test-deps: Makefile | $(B)/.deps
	@$(call install_missing,$(TEST_DEPS))
	@touch $@

deps: $(B)/.deps
test-deps: $(B)/.test-deps

# The compiler and flags everything was built with: when they change (make
# CC=clang after a gcc build, other CFLAGS), everything is rebuilt. WERROR is
# left out: it changes no object, and make, make test, make again must not
# rebuild all each time (the sanitizer objects that make test compiles cover
# the sources with it, and CI builds from a clean tree).
BUILD_FLAGS = $(CC) $(TT_CPPFLAGS) $(CPPFLAGS) $(WARN) $(CFLAGS) | $(SAN) | $(LDFLAGS) | $(LDLIBS)
$(B)/.flags: FORCE | $(B)/.deps
	$(file >$@.new,$(BUILD_FLAGS))
	@if cmp -s $@.new $@; then rm -f $@.new; else mv -f $@.new $@; fi
FORCE:

# ---- the program -----------------------------------------------------------
$(B)/%.o: %.c $(B)/.flags
	@mkdir -p $(dir $@)
	$(CC) $(INC_$(LAYER)) $(ALL_CFLAGS) $(call pkgcflags,$(PKG_$(LAYER))) -MMD -MP -c $< -o $@

# one library per layer: build/libtrackturn.a (core), build/libtrackturn-fig.a, ...
define layer_lib
$(1)/$(firstword $(LIBS_$(2))): $(SRC_$(2):%.c=$(1)/%.o)
	@mkdir -p $(1)
	@rm -f $$@
	$$(AR) rcs $$@ $$^
endef
$(foreach l,$(LAYERS),$(eval $(call layer_lib,$(B),$(l)))$(eval $(call layer_lib,$(A),$(l))))

$(B)/trackturn: $(B)/tui/main.o $(addprefix $(B)/,$(LIBS_app))
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) $^ -o $@ $(call pkglibs,$(PKG_app)) -lm $(LDLIBS)

run: $(B)/trackturn
	./$(B)/trackturn

# ---- tests -----------------------------------------------------------------
# A unit test links the libraries of its layer (test_layer) and no more.
.SECONDEXPANSION:
$(B)/tests/%: tests/unit/%.c $$(addprefix $(B)/,$$(LIBS_$$(call test_layer,$$*))) $(B)/.flags \
              | $(B)/.test-deps
	@mkdir -p $(dir $@)
	$(CC) $(INC_$(call test_layer,$*)) $(ALL_CFLAGS) $(LDFLAGS) $(call pkgcflags,cmocka) \
	  -DTT_SOURCE_DIR='"$(CURDIR)"' -DTT_TEST_LOCPATH='"$(abspath $(B))/test-locale"' -MMD -MP \
	  $< $(addprefix $(B)/,$(LIBS_$(call test_layer,$*))) -o $@ \
	  $(call pkglibs,cmocka $(PKG_$(call test_layer,$*))) -lm $(LDLIBS)

$(A)/%.o: %.c $(B)/.flags
	@mkdir -p $(dir $@)
	$(CC) $(INC_$(LAYER)) $(ALL_CFLAGS) $(SAN) $(call pkgcflags,$(PKG_$(LAYER))) -MMD -MP -c $< -o $@

$(A)/tests/%: tests/unit/%.c $$(addprefix $(A)/,$$(LIBS_$$(call test_layer,$$*))) $(B)/.flags \
              | $(B)/.test-deps
	@mkdir -p $(dir $@)
	$(CC) $(INC_$(call test_layer,$*)) $(ALL_CFLAGS) $(SAN) $(LDFLAGS) $(call pkgcflags,cmocka) \
	  -DTT_SOURCE_DIR='"$(CURDIR)"' -DTT_TEST_LOCPATH='"$(abspath $(B))/test-locale"' -MMD -MP \
	  $< $(addprefix $(A)/,$(LIBS_$(call test_layer,$*))) -o $@ \
	  $(call pkglibs,cmocka $(PKG_$(call test_layer,$*))) -lm $(LDLIBS)

$(B)/screen-test: $(SCREEN_SRC) $(wildcard tests/screen/*.h) $(B)/libtrackturn.a $(B)/.flags \
                  | $(B)/trackturn $(B)/.test-deps
	$(CC) $(INC_core) $(ALL_CFLAGS) $(LDFLAGS) $(call pkgcflags,vterm) $(SCREEN_SRC) \
	  $(B)/libtrackturn.a -o $@ $(call pkglibs,vterm $(PKG_CORE)) -lutil -lm $(LDLIBS)

unit-test: $(UNIT_BIN)
	@sh tests/run-unit.sh plain $(UNIT_BIN)

asan-test: $(ASAN_UNIT_BIN)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  sh tests/run-unit.sh asan $(ASAN_UNIT_BIN)

valgrind-test: $(B)/trackturn $(UNIT_BIN) | $(B)/.test-deps
	@sh tests/run-valgrind.sh $(B)

$(B)/golden-cmp: tests/golden/golden-cmp.c $(B)/.flags
	$(CC) $(ALL_CFLAGS) $(LDFLAGS) -MMD -MP $< -o $@ -lm $(LDLIBS)

golden-test: $(B)/trackturn $(B)/golden-cmp | $(B)/.test-deps
	@tests/golden/run.sh $(B)/trackturn

screen-test: $(B)/trackturn $(B)/screen-test
	@./$(B)/screen-test ./$(B)/trackturn

completion-test: $(B)/trackturn | $(B)/.test-deps
	@tests/completion/run.sh $(B)/trackturn

install-test: $(B)/trackturn
	@MAKE="$(MAKE)" tests/install/run.sh $(B)

# the project's own test build: warnings are errors here (the benchmark is
# built, not run: timings never fail a test)
test: $(B)/.test-deps
	@{ $(MAKE) --no-print-directory -k WERROR=-Werror \
	     unit-test asan-test valgrind-test golden-test screen-test completion-test install-test \
	     $(B)/bench; \
	   echo $$? > $(B)/test-rc; } 2>&1 | tee $(B)/test-log; \
	  sh tests/summarise.sh $(B)/test-log "$$(cat $(B)/test-rc)"

# ---- benchmark -------------------------------------------------------------
$(B)/bench: tests/bench/bench.c $(B)/libtrackturn.a $(B)/.flags
	$(CC) $(INC_core) $(ALL_CFLAGS) $(LDFLAGS) -MMD -MP $< $(B)/libtrackturn.a -o $@ \
	  $(call pkglibs,$(PKG_CORE)) -lm $(LDLIBS)

bench: $(B)/bench $(B)/trackturn
	./$(B)/bench
	@if [ -x tests/bench/ui-bench.sh ]; then tests/bench/ui-bench.sh ./$(B)/trackturn; fi

# ---- fuzzing (clang + libFuzzer) -------------------------------------------
# One harness per parser, and the model: preset files, field-check CSV,
# "number unit" values, KEY=VALUE assignments, and every valid scenario
# within its budget (tests/fuzz/*.c say what each asserts).
FUZZ_SECONDS ?= 60
FUZZERS = preset fieldcheck units set model
FUZZ_SEEDS_preset = presets
FUZZ_SEEDS_fieldcheck = tests/data
FUZZ_LEN_model = 64
FUZZ_TIMEOUT_model = 10

$(B)/fuzz-%: tests/fuzz/fuzz_%.c $(CORE_SRC) $(wildcard core/*.h) | $(B)/.deps
	@mkdir -p $(B)
	clang -std=c17 -g -O1 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Icore \
	  -fsanitize=fuzzer,address,undefined $(filter %.c,$^) -o $@ $(call pkglibs,$(PKG_CORE)) -lm

# a crash, a leak, a broken promise (abort) or a run past -timeout fails;
# the model fuzzer's timeout is a point that outlives its budget by far
fuzz: $(FUZZERS:%=$(B)/fuzz-%)
	@for f in $(FUZZERS); do \
	  mkdir -p $(B)/fuzz-corpus-$$f; \
	  case $$f in preset) seeds="$(FUZZ_SEEDS_preset)";; fieldcheck) seeds="$(FUZZ_SEEDS_fieldcheck)";; *) seeds="";; esac; \
	  case $$f in model) len=$(FUZZ_LEN_model); to=$(FUZZ_TIMEOUT_model);; *) len=8192; to=5;; esac; \
	  echo "fuzz $$f: $(FUZZ_SECONDS) s"; \
	  ./$(B)/fuzz-$$f -max_total_time=$(FUZZ_SECONDS) -max_len=$$len -timeout=$$to -rss_limit_mb=1024 \
	    $(B)/fuzz-corpus-$$f $$seeds || exit 1; \
	done

# ---- install ---------------------------------------------------------------
# What install writes, as SOURCE:TARGET:MODE (TARGET below DESTDIR); uninstall
# removes exactly these files. The folders install had to create go to
# $(B)/installed-dirs (one "DESTDIR+PREFIX<tab>folder" a line), so that
# uninstall removes those again, deepest first and only when empty; with no
# such record it removes only the program's own folders, when empty.
COMPLETION    = tui/batch/trackturn.bash-completion
INSTALL_FILES = $(B)/trackturn:$(BINDIR)/trackturn:755 docs/trackturn.1:$(MANDIR)/trackturn.1:644 \
                $(COMPLETION):$(BASHCOMPDIR)/trackturn:644 \
                $(foreach p,$(sort $(wildcard presets/*.ini)),$(p):$(DATADIR)/$(p):644)
INSTALLED_DIRS = $(B)/installed-dirs
install_key    = $(DESTDIR)$(PREFIX)

install: $(B)/trackturn
	@for f in $(INSTALL_FILES); do \
	  src=$${f%%:*}; rest=$${f#*:}; dst=$(DESTDIR)$${rest%:*}; mode=$${rest##*:}; \
	  case $$dst in /*) p="";; *) p=.;; esac; \
	  for part in $$(echo "$${dst%/*}" | tr / ' '); do p=$$p/$$part; \
	    if [ ! -d "$$p" ]; then \
	      mkdir "$$p" || exit 1; printf '%s\t%s\n' "$(install_key)" "$$p" >> $(INSTALLED_DIRS); \
	    fi; \
	  done; \
	  echo "install -m $$mode $$src $$dst"; install -m $$mode "$$src" "$$dst" || exit 1; \
	done

uninstall:
	@for f in $(INSTALL_FILES); do rest=$${f#*:}; dst=$(DESTDIR)$${rest%:*}; \
	  if [ -f "$$dst" ] || [ -L "$$dst" ]; then echo "rm -f $$dst"; rm -f "$$dst" || exit 1; fi; \
	done
	@tab=$$(printf '\t'); key="$(install_key)"; \
	if [ -f $(INSTALLED_DIRS) ]; then \
	  dirs=$$(while IFS=$$tab read -r k d; do [ "$$k" = "$$key" ] && echo "$$d"; done \
	          < $(INSTALLED_DIRS) | sort -r -u); \
	  while IFS=$$tab read -r k d; do [ "$$k" = "$$key" ] || printf '%s\t%s\n' "$$k" "$$d"; done \
	    < $(INSTALLED_DIRS) > $(INSTALLED_DIRS).new; mv $(INSTALLED_DIRS).new $(INSTALLED_DIRS); \
	  [ -s $(INSTALLED_DIRS) ] || rm -f $(INSTALLED_DIRS); \
	else \
	  dirs="$(DESTDIR)$(DATADIR)/presets $(DESTDIR)$(DATADIR)"; \
	fi; \
	for d in $$dirs; do \
	  if [ -d "$$d" ]; then \
	    if rmdir "$$d" 2> /dev/null; then echo "rmdir $$d"; else echo "kept $$d (not empty)"; fi; \
	  fi; \
	done

# ---- Debian package --------------------------------------------------------
# dpkg-buildpackage -us -uc -b in a copy of the tree under $(B)/deb (so that
# its clean step leaves this build alone and the results land there), then
# lintian. Installs the packaging tools and the Build-Depends it lacks.
DEB_TOOLS = dpkg-buildpackage=dpkg-dev dpkg-checkbuilddeps=dpkg-dev dh=debhelper lintian=lintian
DEB_DIR   = $(B)/deb
deb:
	@$(call install_missing,$(DEB_TOOLS))
	@missing=$$(dpkg-checkbuilddeps 2>&1 | sed -n 's/.*Unmet build dependencies: //p' | \
	            sed -e 's/([^)]*)//g' -e 's/<[^>]*>//g' -e 's/|[^ ]*//g'); \
	if [ -n "$$missing" ]; then $(call apt_install,$$missing); fi
	@v=$$(dpkg-parsechangelog -S Version); [ "$$v" = "$(VERSION)" ] || \
	  { echo "trackturn: debian/changelog is at $$v, the Makefile at $(VERSION)"; exit 1; }
	rm -rf $(DEB_DIR)
	mkdir -p $(DEB_DIR)/trackturn-$(VERSION)
	tar -c --exclude=./build --exclude='./$(B)' --exclude=./.git . | tar -x -C $(DEB_DIR)/trackturn-$(VERSION)
	cd $(DEB_DIR)/trackturn-$(VERSION) && dpkg-buildpackage -us -uc -b
	lintian --fail-on error,warning $(DEB_DIR)/trackturn_$(VERSION)_*.changes
	@ls $(DEB_DIR)/*.deb

clean:
	rm -rf $(B)

-include $(OBJ:.o=.d) $(ASAN_OBJ:.o=.d) $(UNIT_BIN:=.d) $(ASAN_UNIT_BIN:=.d) $(B)/golden-cmp.d $(B)/bench.d
