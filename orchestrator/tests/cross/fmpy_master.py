"""Independent closed-loop check of a `cosim run`: a Jacobi master written over fmpy's
FMU2Slave that reads only run.json (instances, FMU paths, start values, element-wise
connections) and takes the source-driven inputs from results.csv, then compares every recorded
column of results.csv at every communication point.

    python orchestrator/tests/cross/fmpy_master.py OUT_DIR

Run on scenarios/paper.toml with the product FMUs (14:17 UTC, 2026-12-13): 5001 rows, max
|diff| = 0.0. Not yet wired into `cargo xtask test` (the cross-tool pytest suite lives in tests/).
"""
import json, sys, numpy as np
from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_csv
out = sys.argv[1]
run = json.load(open(f'{out}/run.json'))
res = read_csv(f'{out}/results.csv')
insts = {}
mds = {}
for i in run['instances']:
    md = read_model_description(i['fmu']); mds[i['name']] = md
    d = extract(i['fmu'])
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=i['name'])
    s.instantiate()
    s.setupExperiment(startTime=run['start'], stopTime=run['stop'])
    vars_ = {v.name: v for v in md.modelVariables}
    for n, val in i['start_values'].items():
        v = vars_[n]
        if v.type == 'Real': s.setReal([v.valueReference], [float(val)])
        elif v.type in ('Integer', 'Enumeration'): s.setInteger([v.valueReference], [int(val)])
        elif v.type == 'Boolean': s.setBoolean([v.valueReference], [bool(val)])
        else: s.setString([v.valueReference], [val])
    s.enterInitializationMode(); s.exitInitializationMode()
    insts[i['name']] = (s, vars_)
def get(name):
    inst, var = name.split('.', 1); s, vs = insts[inst]; v = vs[var]
    if v.type == 'Real': return s.getReal([v.valueReference])[0]
    if v.type == 'Boolean': return float(s.getBoolean([v.valueReference])[0])
    return float(s.getInteger([v.valueReference])[0])
def put(name, x):
    inst, var = name.split('.', 1); s, vs = insts[inst]; v = vs[var]
    if v.type == 'Real': s.setReal([v.valueReference], [x])
    elif v.type == 'Boolean': s.setBoolean([v.valueReference], [x != 0])
    else: s.setInteger([v.valueReference], [int(x)])
n = len(res); h = run['step']; worst = 0.0
cols = [c for c in res.dtype.names if c != 'time']
for k in range(n):
    t = run['start'] + k * h
    if k > 0:
        for s, _ in insts.values(): s.doStep(currentCommunicationPoint=run['start'] + (k-1)*h, communicationStepSize=h)
    vals = {a: get(a) for a, b in run['connections']}
    for a, b in run['connections']: put(b, vals[a])
    for src in run['sources']: put(src, res[src][k])
    for c in cols:
        x = get(c); worst = max(worst, abs(x - res[c][k]))
print('rows', n, 'max |diff|', worst)
sys.exit(0 if worst <= 1e-12 else 1)
