"""RigidRotor: a drivetrain model made outside tribodyn, with pythonfmu, that uses two
JournalBearing FMUs as its force elements (tests/python/test_third_party_rotor.py builds it).

A rigid shaft turning at a constant speed w, mass M and transverse inertia It about its centre of
mass G, on two bearings at the axial positions a1 and a2 from G, with an unbalance m_u e at a_u
and gravity along -x. Its translation r_G = (x, y) and small tilts th = (dx/da, dy/da) obey

    M r_G'' = F1 + F2 + U + M g,
    It th'' = a1 F1 + a2 F2 + a_u U,      U = m_u e w^2 (cos w t, sin w t),

journal n at r_n = r_G + a_n th (no gyroscopic moment: the point is the coupling, not the
rotor). The bearing forces come in from the JournalBearing FMUs one communication step late, as
any plain master hands them on. With `force_law` = 1 (the recipe of docs/fmu-guide.md) the rotor
continues each force from the journal motion it was evaluated at, which the bearing reports:

    F_n(r, v) = F0_n - K_n (r - r0_n) - C_n (v - v0_n),

K, C the bearing's stiffness and damping outputs, (r0, v0) its evaluated_* outputs, so the stiff
film acts implicitly inside the rotor's own integrator. With `force_law` = 0 the force is held
over the step. The rotor integrates in classical Runge-Kutta substeps short enough for the film's
rates, h max(C/m, sqrt(K/m)) <= 1 (m the smallest mass a journal's film moves).

What the rotor sends the bearings (bearing<n>_journal_*) is its journal motion predicted `lead`
communication steps ahead, r + v tau + a tau^2 / 2 and v + a tau (tau = lead h, a the
acceleration at the end of its step): in a master that hands outputs on at each communication
point, the force evaluated from what the rotor sends at t_k acts over [t_k+1, t_k+2], whose
midpoint is 1.5 steps ahead, so lead = 1.5 linearises the film where it acts. lead = 0 sends the
journal motion itself. journal<n>_* are always the journal motion itself."""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

COEFFICIENTS = [f"{k}_{ij}" for k in ("stiffness", "damping") for ij in ("xx", "xy", "yx", "yy")]
EVALUATED = [f"evaluated_{a}" for a in ("x", "y", "vx", "vy")]


class RigidRotor(Fmi2Slave):
    author = "tribodyn tests"
    description = "Rigid unbalanced rotor on two journal bearings taken as force elements"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.mass = 50.0
        self.transverse_inertia = 0.5
        self.bearing1_position = -0.15
        self.bearing2_position = 0.15
        self.unbalance = 2e-3
        self.unbalance_position = 0.05
        self.speed = 3000.0 * math.pi / 30.0
        self.gravity = 9.81
        self.force_law = 1
        for name in ["mass", "transverse_inertia", "bearing1_position", "bearing2_position", "unbalance",
                     "unbalance_position", "speed", "gravity"]:
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.register_variable(Integer("force_law", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        for n in (1, 2):
            for p in ["force_x", "force_y"] + COEFFICIENTS + EVALUATED:
                setattr(self, f"bearing{n}_{p}", 0.0)
                self.register_variable(Real(f"bearing{n}_{p}", causality=Fmi2Causality.input))
        # State: r_G, th and their rates.
        self.q = [0.0] * 4
        self.v = [0.0] * 4
        for n in (1, 2):
            for i, a in enumerate(("x", "y", "vx", "vy")):
                name = f"journal{n}_{a}"
                self.register_variable(Real(name, causality=Fmi2Causality.output,
                                            getter=lambda n=n, i=i: self.journal(n)[i]))
        self.register_variable(Real("journal_speed", causality=Fmi2Causality.output, getter=lambda: self.speed))
        # The journal motion sent to the bearings: predicted `lead` communication steps ahead.
        self.lead = 0.0
        self.register_variable(Real("lead", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
        self.a = [0.0] * 4
        self.h = 0.0
        for n in (1, 2):
            for i, a in enumerate(("x", "y", "vx", "vy")):
                self.register_variable(Real(f"bearing{n}_journal_{a}", causality=Fmi2Causality.output,
                                            getter=lambda n=n, i=i: self.sent_to_bearing(n)[i]))

    def sent_to_bearing(self, n):
        tau = self.lead * self.h
        a = self.bearing1_position if n == 1 else self.bearing2_position
        q = [x + tau * v + 0.5 * tau * tau * acc for x, v, acc in zip(self.q, self.v, self.a)]
        v = [v + tau * acc for v, acc in zip(self.v, self.a)]
        return (q[0] + a * q[2], q[1] + a * q[3], v[0] + a * v[2], v[1] + a * v[3])

    def journal(self, n):
        a = self.bearing1_position if n == 1 else self.bearing2_position
        return (self.q[0] + a * self.q[2], self.q[1] + a * self.q[3], self.v[0] + a * self.v[2], self.v[1] + a * self.v[3])

    def bearing(self, n):
        get = lambda p: getattr(self, f"bearing{n}_{p}")
        return ((get("force_x"), get("force_y")), [get(p) for p in COEFFICIENTS], [get(p) for p in EVALUATED])

    def accelerations(self, q, v, t, bearings):
        forces = []
        for n, (f0, kc, at) in zip((1, 2), bearings):
            a = self.bearing1_position if n == 1 else self.bearing2_position
            r = (q[0] + a * q[2], q[1] + a * q[3])
            u = (v[0] + a * v[2], v[1] + a * v[3])
            if self.force_law == 1:
                k, c = kc[:4], kc[4:]
                dr, du = (r[0] - at[0], r[1] - at[1]), (u[0] - at[2], u[1] - at[3])
                f = (f0[0] - k[0] * dr[0] - k[1] * dr[1] - c[0] * du[0] - c[1] * du[1],
                     f0[1] - k[2] * dr[0] - k[3] * dr[1] - c[2] * du[0] - c[3] * du[1])
            else:
                f = f0
            forces.append((a, f))
        w = self.speed
        u = (self.unbalance * w * w * math.cos(w * t), self.unbalance * w * w * math.sin(w * t))
        fx = sum(f[0] for _, f in forces) + u[0] - self.mass * self.gravity
        fy = sum(f[1] for _, f in forces) + u[1]
        mx = sum(a * f[0] for a, f in forces) + self.unbalance_position * u[0]
        my = sum(a * f[1] for a, f in forces) + self.unbalance_position * u[1]
        return [fx / self.mass, fy / self.mass, mx / self.transverse_inertia, my / self.transverse_inertia]

    def substeps(self, h, bearings):
        lever = max(abs(self.bearing1_position), abs(self.bearing2_position))
        m = min(0.5 * self.mass, self.transverse_inertia / lever ** 2)
        rate = 0.0
        if self.force_law == 1:
            for _, kc, _ in bearings:
                k, c = kc[:4], kc[4:]
                rate = max(rate, (abs(c[0]) + abs(c[1])) / m, (abs(c[2]) + abs(c[3])) / m,
                           math.sqrt((abs(k[0]) + abs(k[1])) / m), math.sqrt((abs(k[2]) + abs(k[3])) / m))
        return max(1, math.ceil(h * rate))

    def do_step(self, current_time, step_size):
        bearings = [self.bearing(1), self.bearing(2)]
        n = self.substeps(step_size, bearings)
        h = step_size / n
        q, v = self.q, self.v
        for k in range(n):
            q, v = runge_kutta_step(q, v, current_time + k * h, h, lambda q, v, t: self.accelerations(q, v, t, bearings))
        self.q, self.v = q, v
        self.a, self.h = self.accelerations(q, v, current_time + step_size, bearings), step_size
        return True


def runge_kutta_step(q, v, t, h, acceleration):
    """One classical Runge-Kutta step of q'' = acceleration(q, q', t)."""
    axpy = lambda a, b, w: [x + w * y for x, y in zip(a, b)]
    a1 = acceleration(q, v, t)
    q2, v2 = axpy(q, v, h / 2), axpy(v, a1, h / 2)
    a2 = acceleration(q2, v2, t + h / 2)
    q3, v3 = axpy(q, v2, h / 2), axpy(v, a2, h / 2)
    a3 = acceleration(q3, v3, t + h / 2)
    q4, v4 = axpy(q, v3, h), axpy(v, a3, h)
    a4 = acceleration(q4, v4, t + h)
    return ([x + h / 6 * (a + 2 * b + 2 * c + d) for x, a, b, c, d in zip(q, v, v2, v3, v4)],
            [x + h / 6 * (a + 2 * b + 2 * c + d) for x, a, b, c, d in zip(v, a1, a2, a3, a4)])
