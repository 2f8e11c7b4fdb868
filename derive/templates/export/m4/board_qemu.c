/* board_qemu.c - the example firmware's board on QEMU mps2-an386: ten periods of the stub board of
 * example/firmware_loop.c without printing (the firmware links no stdio; the actuators follow
 * their command at once), then exit 0.
 * Part of the glider export (derive/templates/export/m4/board_qemu.c). */
#include "glider_robot.h"
#include "example_glide.h"

int board_wait_for_tick(void);
void board_read_sensors(glider_real y[GLIDER_N_MEASUREMENT]);
void board_write_actuators(const glider_real u[GLIDER_N_INPUT]);
void board_read_actuators(glider_real u[GLIDER_N_INPUT]);
void board_report(unsigned long period, int status, const glider_output *out);

static unsigned long ticks;
static volatile glider_real last_u[GLIDER_N_INPUT];

int board_wait_for_tick(void) { return ticks++ < 10; }

void board_read_sensors(glider_real y[GLIDER_N_MEASUREMENT])
{
    int i;
    for (i = 0; i < GLIDER_N_MEASUREMENT; i++) y[i] = example_glide_measurement[i];
    y[GLIDER_MEASUREMENT_x] -= (glider_real)0.5;
}

void board_write_actuators(const glider_real u[GLIDER_N_INPUT])
{
    int i;
    for (i = 0; i < GLIDER_N_INPUT; i++) last_u[i] = u[i];
}

void board_read_actuators(glider_real u[GLIDER_N_INPUT])
{
    int i;
    for (i = 0; i < GLIDER_N_INPUT; i++) u[i] = last_u[i];
}

void board_report(unsigned long period, int status, const glider_output *out)
{
    (void)period; (void)status; (void)out;
}
