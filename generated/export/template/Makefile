# Makefile of an exported glider library (`glider export c`; README.md in this folder).
# GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/Makefile).
#
# Host (any C99 compiler; gcc or clang):
#   make            the static library build/host/libglider_robot.a
#   make test       golden vectors (parameters in the struct, and baked in), symbol table, example
#   make shared     build/host/libglider_robot.so (for ctypes, hardware-in-the-loop)
#   make bench      nanoseconds per call on this machine
#   make example    the example firmware loop with a stub board, run
# Cortex-M4F (gcc-arm-none-eabi, libnewlib-arm-none-eabi; qemu-system-arm for the runs):
#   make m4         cross-compile, flash and RAM per function (arm-none-eabi-size, nm)
#   make m4-test    the golden-vector test on an emulated Cortex-M4 (QEMU mps2-an386, semihosting)
#   make m4-count   instructions per call on the emulator (a QEMU plugin built here)
# Variables: OPT (-O2), CC (host compiler), BAKED=1 (parameters as constants for `make`, `m4`).

CC      ?= cc
OPT     ?= -O2
BAKED   ?= 0
STRICT  := -std=c99 -Wall -Wextra -Werror -pedantic -Wdouble-promotion -Wfloat-conversion
# -fno-math-errno: sqrt becomes one instruction (values unchanged). -fno-tree-loop-distribute-patterns:
# no memcpy/memset calls for the copy loops, so the library needs nothing but libm.
MATH    := -fno-math-errno -fno-tree-loop-distribute-patterns
CFLAGS  := $(STRICT) $(OPT) $(MATH) -I. -Itest
LIB_SRC := $(sort $(wildcard glider_*.c))
GEN_FN  := $(basename $(filter-out glider_robot.c glider_vehicle.c,$(LIB_SRC)))
WRAPPER_FN := glider_init glider_step glider_control_step glider_control_applied glider_estimate \
              glider_observe glider_law glider_robust_law glider_robust_advance glider_pid_law \
              glider_config_ok glider_build glider_sizeof
SINGLE  := $(shell sed -n 's/^\#define GLIDER_SINGLE \([01]\).*/\1/p' glider_robot_config.h)
FLOATCHECK := $(if $(filter 1,$(SINGLE)),float,)

H  := build/host
HB := build/host-baked
M  := build/m4$(if $(filter 1,$(BAKED)),-baked,)

.PHONY: all lib test test-struct test-baked check-symbols shared bench example m4 m4-test m4-count \
        m4-example clean
.SECONDARY:

all: lib
lib: $(if $(filter 1,$(BAKED)),$(HB),$(H))/libglider_robot.a

$(H) $(HB) $(M):
	mkdir -p $@

$(H)/%.o: %.c glider_robot.h glider_robot_config.h glider_gen.h | $(H)
	$(CC) $(CFLAGS) -DGLIDER_BAKED=0 -c $< -o $@
$(HB)/%.o: %.c glider_robot.h glider_robot_config.h glider_gen.h | $(HB)
	$(CC) $(CFLAGS) -DGLIDER_BAKED=1 -c $< -o $@
$(H)/pic/%.o: %.c glider_robot.h glider_robot_config.h glider_gen.h
	@mkdir -p $(H)/pic
	$(CC) $(CFLAGS) -DGLIDER_BAKED=0 -fPIC -c $< -o $@

$(H)/libglider_robot.a: $(addprefix $(H)/,$(LIB_SRC:.c=.o))
	rm -f $@ && ar rcs $@ $^
$(HB)/libglider_robot.a: $(addprefix $(HB)/,$(LIB_SRC:.c=.o))
	rm -f $@ && ar rcs $@ $^

$(H)/test_golden: test/test_golden.c test/golden_vectors.h $(H)/libglider_robot.a
	$(CC) $(CFLAGS) -DGLIDER_BAKED=0 $< $(H)/libglider_robot.a -lm -o $@
$(HB)/test_golden: test/test_golden.c test/golden_vectors.h $(HB)/libglider_robot.a
	$(CC) $(CFLAGS) -DGLIDER_BAKED=1 $< $(HB)/libglider_robot.a -lm -o $@

test: test-struct test-baked check-symbols example
test-struct: $(H)/test_golden
	./$(H)/test_golden
test-baked: $(HB)/test_golden
	./$(HB)/test_golden
check-symbols: $(H)/libglider_robot.a $(HB)/libglider_robot.a
	sh tools/check_symbols.sh nm $(FLOATCHECK) $(addprefix $(H)/,$(LIB_SRC:.c=.o)) \
	    $(addprefix $(HB)/,$(LIB_SRC:.c=.o))

shared: $(H)/libglider_robot.so
$(H)/libglider_robot.so: $(addprefix $(H)/pic/,$(LIB_SRC:.c=.o))
	$(CC) -shared $^ -lm -o $@

$(H)/bench: test/bench.c test/golden_vectors.h $(H)/libglider_robot.a
	$(CC) $(CFLAGS) -DGLIDER_BAKED=0 $< $(H)/libglider_robot.a -lm -o $@
$(HB)/bench: test/bench.c test/golden_vectors.h $(HB)/libglider_robot.a
	$(CC) $(CFLAGS) -DGLIDER_BAKED=1 $< $(HB)/libglider_robot.a -lm -o $@
bench: $(H)/bench $(HB)/bench
	./$(H)/bench
	./$(HB)/bench

$(H)/firmware_loop: example/firmware_loop.c example/example_glide.h $(H)/libglider_robot.a
	$(CC) $(CFLAGS) -Iexample -DGLIDER_BAKED=0 $< $(H)/libglider_robot.a -lm -o $@
example: $(H)/firmware_loop
	./$(H)/firmware_loop

# ---- Cortex-M4F, hard float, single-precision FPU ----------------------------------------
CROSS   := arm-none-eabi-
ARCH    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
M4FLAGS := $(ARCH) $(STRICT) $(OPT) $(MATH) -ffunction-sections -fdata-sections -fstack-usage \
           -I. -Itest -Im4 -Iexample -DGLIDER_BAKED=$(BAKED)
M4LD    := $(ARCH) --specs=rdimon.specs -nostartfiles -T m4/mps2_an386.ld -Wl,--gc-sections
M4LDMIN := $(ARCH) --specs=nano.specs --specs=nosys.specs -nostartfiles -T m4/mps2_an386.ld \
           -Wl,--gc-sections
QEMU    := qemu-system-arm -M mps2-an386 -nographic -semihosting-config enable=on,target=native
need     = @command -v $(1) >/dev/null 2>&1 || { echo "$(1) not found: install $(2)"; exit 2; }
M4_OBJ  := $(addprefix $(M)/,$(LIB_SRC:.c=.o))

$(M)/%.o: %.c glider_robot.h glider_robot_config.h glider_gen.h | $(M)
	$(call need,$(CROSS)gcc,gcc-arm-none-eabi and libnewlib-arm-none-eabi)
	$(CROSS)gcc $(M4FLAGS) -c $< -o $@
$(M)/startup.o: m4/startup.c | $(M)
	$(CROSS)gcc $(M4FLAGS) -DUSE_RDIMON -c $< -o $@
$(M)/startup_min.o: m4/startup.c | $(M)
	$(CROSS)gcc $(M4FLAGS) -c $< -o $@
$(M)/bench_m4.o: m4/bench.c | $(M)
	$(CROSS)gcc $(M4FLAGS) -c $< -o $@
$(M)/test_golden.o: test/test_golden.c test/golden_vectors.h | $(M)
	$(CROSS)gcc $(M4FLAGS) -c $< -o $@
$(M)/test_golden.elf: $(M)/startup.o $(M)/bench_m4.o $(M)/test_golden.o $(M4_OBJ)
	$(CROSS)gcc $(M4LD) -Wl,-Map=$(M)/test_golden.map $^ -lm -o $@
$(M)/firmware_loop.o: example/firmware_loop.c example/example_glide.h | $(M)
	$(CROSS)gcc $(M4FLAGS) -DGLIDER_BOARD -c $< -o $@
$(M)/board_qemu.o: m4/board_qemu.c | $(M)
	$(CROSS)gcc $(M4FLAGS) -c $< -o $@
$(M)/firmware_loop.elf: $(M)/startup_min.o $(M)/firmware_loop.o $(M)/board_qemu.o $(M4_OBJ)
	$(CROSS)gcc $(M4LDMIN) -Wl,-Map=$(M)/firmware_loop.map $^ -lm -o $@

# Flash and RAM per function: each generated function is its own object (size: text, data,
# bss), then what the linked firmware keeps of it (nm: every symbol of the function's name).
m4: $(M)/firmware_loop.elf
	sh tools/check_symbols.sh $(CROSS)nm $(FLOATCHECK) $(M4_OBJ)
	@echo "== arm-none-eabi-size of each library object (bytes; -ffunction-sections, before --gc-sections)"
	@$(CROSS)size $(M4_OBJ)
	@echo "== kept in the linked example firmware (--gc-sections), bytes of flash per function"
	@for f in $(GEN_FN); do \
	  $(CROSS)nm -S -t d $(M)/firmware_loop.elf | awk -v f=$$f \
	    'index($$4, f) == 1 && $$3 ~ /^[TtRr]$$/ {n += $$2} END {printf "SIZE %s flash %d\n", f, n}'; \
	done
	@$(CROSS)nm -S -t d $(M)/firmware_loop.elf | awk -v names=" $(WRAPPER_FN) " \
	  'index(names, " " $$4 " ") {n += $$2} END {printf "SIZE wrapper flash %d\n", n}'
	@$(CROSS)nm -S -t d $(M)/firmware_loop.elf | awk \
	  '$$4 == "glider_vehicle" {printf "SIZE glider_vehicle (the config) flash %d\n", $$2}'
	@echo "== stack frame of each library function (-fstack-usage, bytes; the peak of a whole call"
	@echo "   is measured by make m4-test: STACK glider_step)"
	@cat $(M4_OBJ:.o=.su) | awk -F'\t' -v names=" $(GEN_FN) $(WRAPPER_FN) " \
	  '{n = split($$1, a, ":"); if (index(names, " " a[n] " ")) print "STACK", a[n], $$2}'
	@echo "== the example firmware: library + loop + libm + startup, no stdio or heap"
	@$(CROSS)size $(M)/firmware_loop.elf

m4-test: $(M)/test_golden.elf
	$(call need,qemu-system-arm,qemu-system-arm)
	$(QEMU) -kernel $<

m4-example: $(M)/firmware_loop.elf
	$(call need,qemu-system-arm,qemu-system-arm)
	$(QEMU) -kernel $<

PLUGIN := build/insncount.so
$(PLUGIN): tools/insncount.c tools/qemu_plugin_api.h
	@mkdir -p build
	$(CC) -std=c99 -D_POSIX_C_SOURCE=200809L -O2 -Wall -Wextra -Werror -pedantic -shared -fPIC \
	    -fvisibility=hidden -Itools $< -o $@

# Exact instruction counts (not cycles): the plugin counts every executed instruction and logs
# the count at each call of bench_mark(), which brackets every call in the test.
m4-count: $(M)/test_golden.elf $(PLUGIN)
	$(call need,qemu-system-arm,qemu-system-arm)
	mark=0x$$($(CROSS)nm $< | awk '$$3 == "bench_mark" {print $$1}'); \
	$(QEMU) -plugin $(PLUGIN),mark=$$mark,out=$(M)/counts.txt -kernel $< > $(M)/count_run.txt; \
	status=$$?; cat $(M)/count_run.txt; test $$status -eq 0
	@awk -v groups="$$(sed -n 's/^GROUPS //p' $(M)/count_run.txt)" -f tools/counts.awk $(M)/counts.txt

clean:
	rm -rf build
