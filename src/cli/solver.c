/* solver.c — the session's cascade solver, loads cache and flutter problem
 * (see solver.h). */
#include "cli/solver.h"

#include <math.h>
#include <string.h>

#include "cli/session.h"

static int same_geometry(const dt_cascade *a, const dt_cascade *b)
{
    return a->mach == b->mach && a->stagger == b->stagger && a->solidity == b->solidity &&
           a->detuning == b->detuning;
}

dt_aero *dt_session_solver(struct dt_session *s)
{
    const dt_cascade *c = &s->p.cascade;
    if (s->aero && same_geometry(&s->aero_cascade, c))
        return s->aero;
    dt_aero_free(s->aero);
    s->aero = NULL;
    char msg[300];
    dt_status st = dt_cascade_check(c, msg, sizeof msg);
    if (st != DT_OK) {
        dt_error(s, "%s", msg);
        return NULL;
    }
    st = dt_aero_new(c, NULL, &s->aero);
    if (st != DT_OK) {
        dt_error(s, "cannot set up the cascade solver: %s", dt_strerror(st));
        return NULL;
    }
    s->aero_cascade = *c;
    return s->aero;
}

int dt_session_provider(struct dt_session *s, dt_loads_fn *fn, void **ctx)
{
    dt_aero *a = dt_session_solver(s);
    if (!a)
        return 1;
    if (!s->loads_cache && !(s->loads_cache = dt_aerocache_new(0)))
        return dt_error(s, "out of memory");
    /* The geometry key: the solver is rebuilt when the geometry changes, but
     * its address may be reused, so the key holds the geometry itself. */
    double key[4] = { s->aero_cascade.mach, s->aero_cascade.stagger, s->aero_cascade.solidity,
                      s->aero_cascade.detuning };
    dt_status st = dt_aerocache_bind(s->loads_cache, dt_aero_provider, a, key, sizeof key);
    if (st != DT_OK)
        return dt_error(s, "cannot bind the loads cache: %s", dt_strerror(st));
    *fn = dt_aerocache_loads;
    *ctx = s->loads_cache;
    return 0;
}

static dt_section section_of(const dt_params *p, int set)
{
    const dt_blade_set *b = &p->set[set];
    double ga = set == DT_SET_O ? p->wa : 1.0;
    dt_section sec = { b->mu, b->ralpha, b->xalpha, b->zetah, b->zetaa, b->ratio * ga, ga };
    return sec;
}

int dt_session_flutter_problem(struct dt_session *s, int sdof, dt_flutter_problem *p)
{
    memset(p, 0, sizeof *p);
    if (dt_session_provider(s, &p->loads, &p->loads_ctx))
        return 1;
    p->cascade = s->p.cascade;
    p->ea = s->p.ea;
    p->structure.set[DT_SET_E] = section_of(&s->p, DT_SET_E);
    p->structure.set[DT_SET_O] = section_of(&s->p, DT_SET_O);
    p->sdof = sdof;
    int detuned = s->p.cascade.detuning != 0.0 || dt_structure_detuned(&p->structure);
    if (detuned && s->p.cascade.blades % 2)
        return dt_error(s, "a detuned rotor needs an even number of blades (blades = %d)",
                        s->p.cascade.blades);
    p->per = detuned ? 2 : 1;
    char msg[300];
    if (dt_flutter_check(p, NULL, msg, sizeof msg) != DT_OK)
        return dt_error(s, "%s", msg);
    return 0;
}

void dt_session_flutter_opts(const struct dt_session *s, dt_flutter_opts *o)
{
    dt_flutter_opts_default(o);
    o->klo = s->p.krange[0];
    o->khi = s->p.krange[1];
    o->resband = s->p.resband;
    o->threads = s->p.threads;
}

void dt_session_solver_free(struct dt_session *s)
{
    dt_aerocache_free(s->loads_cache);
    s->loads_cache = NULL;
    dt_aero_free(s->aero);
    s->aero = NULL;
}

double dt_phase_deg(int per, int r, int blades)
{
    return 360.0 * per * r / blades;
}

int dt_solver_error(struct dt_session *s, dt_status st, double k, double phase_deg, int per)
{
    const char *name = per == 1 ? "beta" : "Phi";
    if (st == DT_ESINGULAR)
        return dt_error(s,
                        "%s = %g deg is exactly at an acoustic resonance at k = %g: the "
                        "coefficients have a square-root branch point there; move %s or k "
                        "slightly (help resonance)",
                        name, phase_deg, k, name);
    return dt_error(s, "aerodynamics at k = %g, %s = %g deg failed: %s", k, name, phase_deg,
                    dt_strerror(st));
}
