/* A plain C importer of any unit's FMU on the FMI 2.0 layer (the vehicle, the
 * driver) that plays a script, so that the binaries of every platform can be
 * driven alike (under wine and qemu too):
 *
 *   unit_script LIBRARY GUID FILE
 *
 * FILE has one command a line:
 *   real VR VALUE       fmi2SetReal (a parameter before init, an input after)
 *   integer VR VALUE    fmi2SetInteger
 *   init                end initialisation
 *   step H              one fmi2DoStep of H from the time reached
 *   print VR ...        the Reals VR ..., one line of %.17g
 *   reset               a new instance at time 0 (printing "reset")
 *
 * The library is instantiated for co-simulation and initialisation entered
 * before the first command and after each reset. Exit status 0 on success; a call that does not
 * return fmi2OK stops the script with a message. */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/fmi2_api.h"

#if defined(_WIN32)
#include <windows.h>

static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *library_symbol(void *library, const char *name)
{
    FARPROC address = GetProcAddress((HMODULE)library, name);
    void *pointer;
    memcpy(&pointer, &address, sizeof pointer);
    return pointer;
}
#else
#include <dlfcn.h>

static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(void *library, const char *name) { return dlsym(library, name); }
#endif

#define MAX_PRINTED 64

static void logger(fmi2ComponentEnvironment environment, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    (void)environment, (void)name;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void fail(const char *what, const char *detail)
{
    fprintf(stderr, "unit_script: %s %s\n", what, detail);
    exit(1);
}

static void *symbol(void *library, const char *name)
{
    void *address = library_symbol(library, name);
    if (!address)
        fail("missing function", name);
    return address;
}

#define BIND(pointer, name) memcpy(&(pointer), &(void *){symbol(library, name)}, sizeof(void *))

static void expect(fmi2Status status, const char *call)
{
    if (status != fmi2OK)
        fail("failed:", call);
}

int main(int argc, char **argv)
{
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean);
    fmi2Status (*setup_experiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*enter_initialization)(fmi2Component);
    fmi2Status (*exit_initialization)(fmi2Component);
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
    fmi2Status (*set_integer)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[]);
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*terminate)(fmi2Component);
    void (*free_instance)(fmi2Component);
    char line[8192];
    double time = 0.0, value;
    unsigned vr;
    fmi2Component c;
    FILE *file;
    void *library;
    if (argc != 4) {
        fprintf(stderr, "usage: unit_script LIBRARY GUID FILE\n");
        return 2;
    }
    if (!(library = open_library(argv[1])))
        fail("cannot load", argv[1]);
    BIND(instantiate, "fmi2Instantiate");
    BIND(setup_experiment, "fmi2SetupExperiment");
    BIND(enter_initialization, "fmi2EnterInitializationMode");
    BIND(exit_initialization, "fmi2ExitInitializationMode");
    BIND(set_real, "fmi2SetReal");
    BIND(set_integer, "fmi2SetInteger");
    BIND(get_real, "fmi2GetReal");
    BIND(do_step, "fmi2DoStep");
    BIND(terminate, "fmi2Terminate");
    BIND(free_instance, "fmi2FreeInstance");
    if (!(file = fopen(argv[3], "r")))
        fail("cannot open", argv[3]);
    c = NULL;
    strcpy(line, "reset");
    do {
        line[strcspn(line, "\r\n")] = '\0';
        if (strcmp(line, "reset") == 0) {
            if (c) {
                expect(terminate(c), "fmi2Terminate");
                free_instance(c);
                printf("reset\n");
            }
            if (!(c = instantiate("unit", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False)))
                fail("instantiation failed for", argv[1]);
            expect(setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "fmi2SetupExperiment");
            expect(enter_initialization(c), "fmi2EnterInitializationMode");
            time = 0.0;
        } else if (sscanf(line, "real %u %lf", &vr, &value) == 2) {
            expect(set_real(c, &vr, 1, &value), "fmi2SetReal");
        } else if (sscanf(line, "integer %u %lf", &vr, &value) == 2) {
            const fmi2Integer integer = (fmi2Integer)value;
            expect(set_integer(c, &vr, 1, &integer), "fmi2SetInteger");
        } else if (strcmp(line, "init") == 0) {
            expect(exit_initialization(c), "fmi2ExitInitializationMode");
        } else if (sscanf(line, "step %lf", &value) == 1) {
            expect(do_step(c, time, value, fmi2True), "fmi2DoStep");
            time += value;
        } else if (strncmp(line, "print", 5) == 0) {
            fmi2ValueReference printed[MAX_PRINTED];
            fmi2Real values[MAX_PRINTED];
            size_t count = 0, k;
            int length, at = 5;
            while (count < MAX_PRINTED && sscanf(line + at, " %u%n", &printed[count], &length) == 1) {
                at += length;
                count++;
            }
            expect(get_real(c, printed, count, values), "fmi2GetReal");
            for (k = 0; k < count; k++)
                printf(k ? " %.17g" : "%.17g", values[k]);
            putchar('\n');
        } else if (line[0]) {
            fail("unreadable line:", line);
        }
    } while (fgets(line, sizeof line, file));
    fclose(file);
    expect(terminate(c), "fmi2Terminate");
    free_instance(c);
    return 0;
}
