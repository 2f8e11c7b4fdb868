/*
 * firmware_loop.c - the control loop on the vehicle, at 1/dt (50 Hz by default), each period:
 *   read the sensors -> glider_control_step (the observer's estimate, the control law) -> write
 *   the actuators -> telemetry -> (the period ends) read the positions the actuators held over it
 *   -> glider_control_applied (the observer's step over the period and, for the robust law, its
 *   memory, with that input).
 *
 * GENERATED FILE - DO NOT EDIT BY HAND (derive/templates/export/example/firmware_loop.c); copy it
 * into the firmware project and edit the copy.
 *
 * On the vehicle: build with -DGLIDER_BOARD and provide the five board_* functions (drivers and
 * the timer), and a reference of your own in reference_at() (a planner, or the package's virtual
 * copy replayed as a table). Without GLIDER_BOARD (`make example`) a stub board stands in: it
 * reports the vehicle sitting 0.5 m behind the reference on the exported vehicle's steady glide
 * (example_glide.h), actuators that cover half the distance to their command each period, and
 * prints the first commands; no dynamics are simulated here (that is what the glider package is
 * for). Without actuator feedback, drop board_read_actuators and glider_control_applied (the
 * next glider_control_step then takes the command as applied), or call glider_step instead of
 * glider_control_step.
 */
#include "glider_robot.h"
#include "example_glide.h"

int board_wait_for_tick(void);                                 /* block until the next period
                                                                  starts; 0 to stop the loop */
void board_read_sensors(glider_real y[GLIDER_N_MEASUREMENT]);  /* x y z (m), phi theta psi
                                                                  (rad), w1 w2 w3 (rad/s) */
void board_write_actuators(const glider_real u[GLIDER_N_INPUT]); /* m0 (kg), rp1 (m), delta
                                                                    (rad) */
void board_read_actuators(glider_real u[GLIDER_N_INPUT]);      /* the positions they held over
                                                                  the period that just ended */
void board_report(unsigned long period, int status, const glider_output *out);

static glider controller;  /* the one instance: static memory, no heap */

/* The reference: here the steady glide of example_glide.h, a straight line at constant speed. */
static void reference_at(unsigned long period, glider_reference *ref)
{
    const glider_real t = (glider_real)period * glider_vehicle.dt;
    int i;
    for (i = 0; i < GLIDER_N_POSE; i++) {
        ref->pose[i] = example_glide_pose[i] + example_glide_pose_dot[i] * t;
        ref->pose_dot[i] = example_glide_pose_dot[i];
        ref->pose_ddot[i] = 0;
    }
    for (i = 0; i < GLIDER_N_INPUT; i++)
        ref->u[i] = example_glide_input[i];  /* the glide's own input (the robust law's band) */
}

int main(void)
{
    glider_real y[GLIDER_N_MEASUREMENT], u_held[GLIDER_N_INPUT];
    glider_reference ref;
    glider_output out;
    unsigned long period = 0;
    int status;

    board_read_sensors(y);
    status = glider_init(&controller, NULL, GLIDER_BACKSTEPPING, y, example_glide_velocity);
    if (status != GLIDER_OK) return 1;
    if (!board_wait_for_tick()) return 0;       /* the first period starts */
    for (;;) {
        board_read_sensors(y);
        reference_at(period, &ref);
        status = glider_control_step(&controller, y, &ref, &out);
        if (status < 0) {  /* a programming error (NULL pointer): hold neutral trim */
            int i;
            for (i = 0; i < GLIDER_N_INPUT; i++) out.u[i] = 0;
        }
        board_write_actuators(out.u);
        board_report(period, status, &out);
        if (!board_wait_for_tick()) break;      /* the period is over, the next one starts */
        board_read_actuators(u_held);
        (void)glider_control_applied(&controller, u_held);  /* GLIDER_MEMORY_* bits: telemetry */
        period++;
    }
    return 0;
}

#ifndef GLIDER_BOARD
#include <stdio.h>

/* Stub board for the host: 10 periods, the vehicle 0.5 m behind the glide's start, actuators
 * that cover half the distance to their command in a period. */
static unsigned long ticks;
static glider_real command[GLIDER_N_INPUT], position[GLIDER_N_INPUT];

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
    for (i = 0; i < GLIDER_N_INPUT; i++) command[i] = u[i];
}

void board_read_actuators(glider_real u[GLIDER_N_INPUT])
{
    int i;
    for (i = 0; i < GLIDER_N_INPUT; i++) {
        position[i] += (command[i] - position[i]) / 2;
        u[i] = position[i];
    }
}

void board_report(unsigned long period, int status, const glider_output *out)
{
    printf("period %2lu status %d: m0 %+.4f kg, rp1 %+.5f m, delta %+.4f rad; rho_e %.3f m\n",
           period, status, (double)out->u[0], (double)out->u[1], (double)out->u[2],
           (double)out->errors[GLIDER_ERRORS_rho_e]);
}
#endif
