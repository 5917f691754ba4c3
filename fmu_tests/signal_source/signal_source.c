/* SignalSource: a minimal FMI 2.0 co-simulation FMU that drives RailWear in the coupled tests
 * (fmu_tests/test_coupled.py builds it with gcc against the FMI 2.0 headers that fmpy ships).
 *
 * Outputs, piecewise-linear functions of the time t at the last communication point:
 *   speed (m/s):  speed_start up to ramp_start, a straight ramp to speed_end at ramp_end,
 *                 speed_end after;
 *   friction (1): friction_dry, except a lubricated stretch: from lubricated_start a straight
 *                 ramp of friction_ramp seconds down to friction_lubricated, held until
 *                 lubricated_end, then a ramp of the same length back to friction_dry
 *                 (friction_ramp = 0: steps; the value at a step's time is the new one).
 * All parameters are tunable (set in stepComplete, they act on the next outputs). The outputs
 * depend on no input; after fmi2DoStep(t, h) they are those of t + h. No FMU states, no
 * derivatives: those calls return fmi2Error. One instance is independent of any other (no
 * global state). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{5e1c7a52-3b0d-4f7e-9a61-0c2d8e4b7f13}"

enum { VR_SPEED = 1, VR_FRICTION = 2 };
enum { P_SPEED_START, P_SPEED_END, P_RAMP_START, P_RAMP_END,
       P_FRICTION_DRY, P_FRICTION_LUB, P_LUB_START, P_LUB_END, P_FRICTION_RAMP, N_PARAMS };
/* Value references of the parameters, in the order of the enum above. */
static const fmi2ValueReference PARAM_VR[N_PARAMS] = {10, 11, 12, 13, 20, 21, 22, 23, 24};
/* Start values: 80 -> 120 km/h between 4.5 and 6.5 s; friction 0.3 from 8.005 s to 9.005 s. */
static const fmi2Real PARAM_START[N_PARAMS] = {
    22.22222222222222, 33.333333333333336, 4.5, 6.5, 1.0, 0.3, 8.005, 9.005, 0.0};

typedef enum { INSTANTIATED, INIT_MODE, STEP_COMPLETE, TERMINATED } State;

typedef struct {
    char *name;
    fmi2CallbackFunctions cb;
    int logging;
    State state;
    fmi2Real time;
    fmi2Real p[N_PARAMS];
} Instance;

static void log_msg(Instance *s, fmi2Status status, const char *fmt, ...) {
    char text[512];
    va_list ap;
    if (!s->cb.logger || (status == fmi2OK && !s->logging)) return;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    s->cb.logger(s->cb.componentEnvironment, s->name, status,
                 status == fmi2OK ? "logAll" : "logStatusError", "%s", text);
}

/* Linear interpolation from a (at t0) to b (at t0 + d); a for t < t0, b from t0 + d on. */
static fmi2Real ramp(fmi2Real t, fmi2Real t0, fmi2Real d, fmi2Real a, fmi2Real b) {
    if (t < t0) return a;
    if (t >= t0 + d) return b;
    return a + (b - a) * ((t - t0) / d);
}

static fmi2Real speed(const Instance *s) {
    const fmi2Real *p = s->p;
    return ramp(s->time, p[P_RAMP_START], p[P_RAMP_END] - p[P_RAMP_START], p[P_SPEED_START],
                p[P_SPEED_END]);
}

static fmi2Real friction(const Instance *s) {
    const fmi2Real *p = s->p;
    if (s->time < p[P_LUB_END])
        return ramp(s->time, p[P_LUB_START], p[P_FRICTION_RAMP], p[P_FRICTION_DRY], p[P_FRICTION_LUB]);
    return ramp(s->time, p[P_LUB_END], p[P_FRICTION_RAMP], p[P_FRICTION_LUB], p[P_FRICTION_DRY]);
}

/* The parameters describe the two functions: ramps forwards, the lubricated ramp down over
 * before the ramp back up starts, speeds and friction factors not negative. */
static int params_valid(Instance *s, const fmi2Real *p) {
    int i;
    for (i = 0; i < N_PARAMS; i++) {
        if (!isfinite(p[i])) {
            log_msg(s, fmi2Error, "parameter #r%u# is not finite", PARAM_VR[i]);
            return 0;
        }
    }
    if (p[P_SPEED_START] < 0 || p[P_SPEED_END] < 0 || p[P_FRICTION_DRY] < 0 || p[P_FRICTION_LUB] < 0 ||
        p[P_FRICTION_RAMP] < 0) {
        log_msg(s, fmi2Error, "speeds, friction factors and friction_ramp must not be negative");
        return 0;
    }
    if (p[P_RAMP_END] < p[P_RAMP_START] || p[P_LUB_END] < p[P_LUB_START] + p[P_FRICTION_RAMP]) {
        log_msg(s, fmi2Error, "need ramp_end >= ramp_start and lubricated_end >= lubricated_start + friction_ramp");
        return 0;
    }
    return 1;
}

static int param_index(fmi2ValueReference vr) {
    int i;
    for (i = 0; i < N_PARAMS; i++)
        if (PARAM_VR[i] == vr) return i;
    return -1;
}

/* The instance pointer and the call's allowed states (bit mask of State). */
static Instance *check(fmi2Component c, unsigned allowed, const char *call) {
    Instance *s = (Instance *)c;
    if (!s) return NULL;
    if (!(allowed & (1u << s->state))) {
        log_msg(s, fmi2Error, "%s is not allowed in state %d", call, (int)s->state);
        return NULL;
    }
    return s;
}
#define ANY ((1u << INSTANTIATED) | (1u << INIT_MODE) | (1u << STEP_COMPLETE) | (1u << TERMINATED))

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cat[]) {
    Instance *s = check(c, ANY, "fmi2SetDebugLogging");
    (void)n;
    (void)cat;
    if (!s) return fmi2Error;
    s->logging = on != fmi2False;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions *cb, fmi2Boolean visible, fmi2Boolean logging) {
    Instance *s;
    (void)resources;
    (void)visible;
    if (!cb || !name || !name[0] || type != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) {
        if (cb && cb->logger)
            cb->logger(cb->componentEnvironment, name ? name : "", fmi2Error, "logStatusError", "%s",
                       "fmi2Instantiate: needs a name, co-simulation and the GUID " GUID);
        return NULL;
    }
    s = (Instance *)calloc(1, sizeof *s);
    if (!s) return NULL;
    s->name = (char *)malloc(strlen(name) + 1);
    if (!s->name) {
        free(s);
        return NULL;
    }
    strcpy(s->name, name);
    s->cb = *cb;
    s->logging = logging != fmi2False;
    s->state = INSTANTIATED;
    memcpy(s->p, PARAM_START, sizeof s->p);
    return s;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *s = (Instance *)c;
    if (!s) return;
    free(s->name);
    free(s);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stop_defined, fmi2Real stop) {
    Instance *s = check(c, 1u << INSTANTIATED, "fmi2SetupExperiment");
    (void)tol_defined;
    (void)tol;
    (void)stop_defined;
    (void)stop;
    if (!s) return fmi2Error;
    s->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *s = check(c, 1u << INSTANTIATED, "fmi2EnterInitializationMode");
    if (!s) return fmi2Error;
    s->state = INIT_MODE;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *s = check(c, 1u << INIT_MODE, "fmi2ExitInitializationMode");
    if (!s || !params_valid(s, s->p)) return fmi2Error;
    s->state = STEP_COMPLETE;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *s = check(c, 1u << STEP_COMPLETE, "fmi2Terminate");
    if (!s) return fmi2Error;
    s->state = TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance *s = check(c, ANY, "fmi2Reset");
    if (!s) return fmi2Error;
    s->state = INSTANTIATED;
    s->time = 0.0;
    memcpy(s->p, PARAM_START, sizeof s->p);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
    Instance *s = check(c, ANY & ~(1u << INSTANTIATED), "fmi2GetReal");
    size_t k;
    if (!s) return fmi2Error;
    for (k = 0; k < n; k++) {
        int i = param_index(vr[k]);
        if (vr[k] == VR_SPEED) value[k] = speed(s);
        else if (vr[k] == VR_FRICTION) value[k] = friction(s);
        else if (i >= 0) value[k] = s->p[i];
        else {
            log_msg(s, fmi2Error, "fmi2GetReal: unknown value reference %u", vr[k]);
            return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
    Instance *s = check(c, (1u << INSTANTIATED) | (1u << INIT_MODE) | (1u << STEP_COMPLETE), "fmi2SetReal");
    fmi2Real p[N_PARAMS];
    size_t k;
    if (!s) return fmi2Error;
    memcpy(p, s->p, sizeof p);
    for (k = 0; k < n; k++) {
        int i = param_index(vr[k]);
        if (i < 0) {
            log_msg(s, fmi2Error, "fmi2SetReal: #r%u# is not a parameter", vr[k]);
            return fmi2Error;
        }
        p[i] = value[k];
    }
    /* Before initialization the parameters are checked together at its end; later a set that
     * breaks them is refused and leaves them as they were. */
    if (s->state == STEP_COMPLETE && !params_valid(s, p)) return fmi2Error;
    memcpy(s->p, p, sizeof p);
    return fmi2OK;
}

/* No Integer, Boolean or String variables: only an empty request is valid. */
static fmi2Status no_variables(fmi2Component c, size_t n, const char *call) {
    Instance *s = check(c, ANY, call);
    if (!s) return fmi2Error;
    if (n == 0) return fmi2OK;
    log_msg(s, fmi2Error, "%s: the FMU has no such variables", call);
    return fmi2Error;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2GetInteger");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2GetBoolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2GetString");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2SetInteger");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2SetBoolean");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)vr; (void)v;
    return no_variables(c, n, "fmi2SetString");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Instance *s = check(c, 1u << STEP_COMPLETE, "fmi2DoStep");
    fmi2Real tol;
    (void)no_prior;
    if (!s) return fmi2Error;
    /* The step must start at this FMU's time (to round-off) and go forwards. */
    tol = 1e-9 * (1.0 + (t < 0 ? -t : t));
    if (!(h > 0) || t - s->time > tol || s->time - t > tol) {
        log_msg(s, fmi2Error, "fmi2DoStep(%.17g, %.17g) at time %.17g", t, h, s->time);
        return fmi2Error;
    }
    s->time = t + h;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    Instance *s = (Instance *)c;
    if (s) log_msg(s, fmi2Error, "fmi2CancelStep: steps are never asynchronous");
    return fmi2Error;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) {
    (void)c; (void)k; (void)v;
    return fmi2Discard;
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    Instance *s = check(c, ANY, "fmi2GetRealStatus");
    if (!s || k != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = s->time;
    return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) {
    (void)c; (void)k; (void)v;
    return fmi2Discard;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    Instance *s = check(c, ANY, "fmi2GetBooleanStatus");
    if (!s || k != fmi2Terminated) return fmi2Discard;
    *v = fmi2False;
    return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) {
    (void)c; (void)k; (void)v;
    return fmi2Discard;
}

/* Capabilities the FMU does not have (its XML says so); importers bind every symbol. */
static fmi2Status unsupported(fmi2Component c, const char *call) {
    Instance *s = (Instance *)c;
    if (s) log_msg(s, fmi2Error, "%s is not supported", call);
    return fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *st) {
    (void)st;
    return unsupported(c, "fmi2GetFMUstate");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate st) {
    (void)st;
    return unsupported(c, "fmi2SetFMUstate");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *st) {
    (void)st;
    return unsupported(c, "fmi2FreeFMUstate");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate st, size_t *size) {
    (void)st; (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate st, fmi2Byte b[], size_t size) {
    (void)st; (void)b; (void)size;
    return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t size, fmi2FMUstate *st) {
    (void)b; (void)size; (void)st;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[],
                                        fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
    (void)vr; (void)n; (void)order; (void)v;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
    (void)vr; (void)n; (void)order; (void)v;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}
