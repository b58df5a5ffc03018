"""A minimal fixed-step Jacobi master over fmpy's FMU2Slave, for the cross-tool tests: an
independent second implementation of the master the orchestrator (`cosim`) implements.

At each communication point t_k = start + k h: read every output, set every input
(connections, then sources at t_k), then doStep every instance from t_k.
"""

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Instance:
    """One FMU2Slave with name -> (value reference, type) lookup."""

    def __init__(self, fmu, name):
        self.md = read_model_description(str(fmu))
        self.dir = extract(str(fmu))
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.name = name

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, values):
        """values: {variable: value}; enumerations by item name or integer."""
        for n, v in values.items():
            var = self.vars[n]
            if var.type == "Real":
                self.slave.setReal([var.valueReference], [float(v)])
            elif var.type == "Boolean":
                self.slave.setBoolean([var.valueReference], [bool(v)])
            elif var.type == "Enumeration" and isinstance(v, str):
                items = [item.name for item in var.declaredType.items]
                self.slave.setInteger([var.valueReference], [items.index(v) + 1])
            else:
                self.slave.setInteger([var.valueReference], [int(v)])

    def get_real(self, names):
        return np.array(self.slave.getReal(self.vr(names)))

    def get(self, name):
        var = self.vars[name]
        if var.type == "Real":
            return self.slave.getReal([var.valueReference])[0]
        if var.type == "Boolean":
            return self.slave.getBoolean([var.valueReference])[0]
        return self.slave.getInteger([var.valueReference])[0]


def vec(name, n):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


def start(instances, start_values, t0=0.0):
    """Instantiate, set start values, initialize every instance."""
    for inst in instances:
        inst.slave.instantiate()
        inst.slave.setupExperiment(startTime=t0)
        inst.set(start_values.get(inst.name, {}))
        inst.slave.enterInitializationMode()
        inst.slave.exitInitializationMode()


def run(instances, connections, sources, t0, stop, h, record=None):
    """Jacobi master. connections: [(src_inst, src_var, dst_inst, dst_var)] of Reals;
    sources: {(inst, var): f(t)}; record: [(inst, var)]. Returns (times, rows)."""
    by_name = {i.name: i for i in instances}
    n = int(round((stop - t0) / h))
    times, rows = [], []
    for k in range(n + 1):
        t = t0 + k * h
        values = [(d, dv, by_name[s].get_real([sv])[0]) for s, sv, d, dv in connections]
        for d, dv, v in values:
            by_name[d].slave.setReal(by_name[d].vr([dv]), [v])
        for (d, dv), f in sources.items():
            by_name[d].slave.setReal(by_name[d].vr([dv]), [float(f(t))])
        if record is not None:
            times.append(t)
            rows.append([by_name[i].get(v) for i, v in record])
        if k == n:
            break
        for inst in instances:
            inst.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    return np.array(times), np.array(rows)


def terminate(instances):
    for inst in instances:
        inst.slave.terminate()
        inst.slave.freeInstance()


def paper_wiring():
    """INTERFACE.md, "Wiring of the paper task"."""
    c = []
    for name, n in (("q", 7), ("dq", 7), ("F_ext", 6), ("K_env", 6)):
        c += [("plant", v, "controller", v) for v in vec(name, n)]
    c += [("controller", v, "plant", v) for v in vec("tau", 7)]
    return c


def minimum_jerk(t, t_start, duration, x_from, x_to):
    """Quintic minimum-jerk segment: position, velocity, acceleration at t."""
    s = np.clip((t - t_start) / duration, 0.0, 1.0)
    d = x_to - x_from
    pos = x_from + d * (10 * s**3 - 15 * s**4 + 6 * s**5)
    inside = 0.0 < (t - t_start) < duration
    vel = d * (30 * s**2 - 60 * s**3 + 30 * s**4) / duration if inside else 0.0 * d
    acc = d * (60 * s - 180 * s**2 + 120 * s**3) / duration**2 if inside else 0.0 * d
    return pos, vel, acc
