#!/usr/bin/env python3
"""The figures of a still tank (cases/still_tank_2d.yaml, still_tank_3d.yaml) from its run:
per particle, from the last frame, the pressure against rho0 g (eta - z) below a quarter of
the depth (rms and mean), the largest speed over sqrt(g H), the first row's pressure and
height, the gaps to the walls; from the gauges over the last 0.5 s, the floor panel's and the
side panel's pressure against hydrostatic. rho0 = 1000 kg/m^3, g = 9.81 m/s^2, h = 1.3 dp as in
those cases. Plain Python, no numpy; prints one JSON object.

usage: still_tank_frame.py RUN_DIR DIM DEPTH DP TANK_X [TANK_Y]
e.g.   still_tank_frame.py runs/still_tank_2d 2 0.5 0.01 1.0"""
import base64, glob, json, math, re, struct, sys

def read_vtu(path):
    text = open(path).read()
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="([^"]+)"(?: NumberOfComponents="(\d+)")? format="binary">([^<]*)</DataArray>', text):
        ty, name, nc, b64 = m.group(1), m.group(2), int(m.group(3) or 1), m.group(4)
        raw = base64.b64decode(b64)
        nbytes = struct.unpack('<Q', raw[:8])[0]
        body = raw[8:8 + nbytes]
        fmt = {'Float64': 'd', 'UInt64': 'Q', 'Int64': 'q', 'UInt8': 'B'}[ty]
        vals = struct.unpack('<%d%s' % (nbytes // struct.calcsize(fmt), fmt), body)
        if nc > 1:
            vals = [vals[i:i + nc] for i in range(0, len(vals), nc)]
        if name not in arrays:  # Points appears once in a frame
            arrays[name] = vals
    return arrays

def main():
    run, dim, H, dp, lx = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
    ly = float(sys.argv[6]) if len(sys.argv) > 6 else None
    rho0, g = 1000.0, 9.81
    frames = sorted(glob.glob(run + '/frames/frame_*.vtu'))
    a = read_vtu(frames[-1])
    pts, p, v = a['Points'], a['pressure'], a['velocity']
    zax = 1 if dim == 2 else 2
    z = [q[zax] for q in pts]
    # free surface: per column (cell dp wide) the top particle + dp/2; eta = median
    cols = {}
    for q in pts:
        key = (int(q[0] // dp),) if dim == 2 else (int(q[0] // dp), int(q[1] // dp))
        cols[key] = max(cols.get(key, -1e9), q[zax])
    tops = sorted(t + dp / 2 for t in cols.values())
    eta = tops[len(tops) // 2]
    def stats(sel):
        e = [(p[i] - rho0 * g * (eta - z[i])) / (rho0 * g * (eta - z[i])) for i in sel]
        n = len(e)
        return n, math.sqrt(sum(x * x for x in e) / n), sum(e) / n
    deep = [i for i in range(len(z)) if z[i] < eta - H / 4]
    n_deep, rms_deep, bias_deep = stats(deep)
    # first row above the floor: the lowest particles, within dp/2 of the lowest
    zmin = min(z)
    row1 = [i for i in range(len(z)) if z[i] < zmin + dp / 2]
    # the first row away from the side walls (2 h from them) too
    h = 1.3 * dp
    def inner(i):
        q = pts[i]
        ok = 2 * h < q[0] < lx - 2 * h
        if dim == 3:
            ok = ok and 2 * h < q[1] < ly - 2 * h
        return ok
    row1i = [i for i in row1 if inner(i)]
    prow = sum(p[i] for i in row1) / len(row1)
    prowi = sum(p[i] for i in row1i) / len(row1i)
    zrow = sum(z[i] for i in row1) / len(row1)
    prow_h = sum(p[i] / (rho0 * g * (eta - z[i])) for i in row1i) / len(row1i)
    # the lowest particle of each column dp wide (away from the side walls): the floor row
    low = {}
    for i, q in enumerate(pts):
        if not inner(i):
            continue
        key = (int(q[0] // dp),) if dim == 2 else (int(q[0] // dp), int(q[1] // dp))
        if key not in low or q[zax] < pts[low[key]][zax]:
            low[key] = i
    lowi = list(low.values())
    col_p = sum(p[i] for i in lowi) / len(lowi) / (rho0 * g * H)
    col_ph = sum(p[i] / (rho0 * g * (eta - z[i])) for i in lowi) / len(lowi)
    col_z = sum(z[i] for i in lowi) / len(lowi) / dp
    vmax = max(math.sqrt(sum(c * c for c in u)) for u in v)
    xs = [q[0] for q in pts]
    out = {
        'frame': frames[-1].split('/')[-1],
        'particles': len(pts),
        'eta_m': eta, 'eta_minus_H_over_dp': (eta - H) / dp,
        'p_err_rms_deep': rms_deep, 'p_err_mean_deep': bias_deep, 'n_deep': n_deep,
        'vmax_over_sqrt_gH': vmax / math.sqrt(g * H),
        'row1_p_over_rho_g_H': prow / (rho0 * g * H),
        'row1_inner_p_over_rho_g_H': prowi / (rho0 * g * H),
        'row1_inner_p_over_hydrostatic': prow_h,
        'row1_z_over_dp': zrow / dp, 'row1_n': len(row1), 'row1_inner_n': len(row1i),
        'floor_row_p_over_rho_g_H': col_p, 'floor_row_p_over_hydrostatic': col_ph,
        'floor_row_z_over_dp': col_z, 'floor_row_n': len(lowi),
        'gap_left_over_dp': min(xs) / dp, 'gap_right_over_dp': (lx - max(xs)) / dp,
        'p_min_over_rho_g_H': min(p) / (rho0 * g * H),
    }
    if dim == 3:
        ys = [q[1] for q in pts]
        out['gap_front_over_dp'] = min(ys) / dp
        out['gap_back_over_dp'] = (ly - max(ys)) / dp
    # gauges over the last 0.5 s: floor panel (read dp/2 into the fluid), side panel at H/4
    import csv, os
    def series(name):
        f = os.path.join(run, 'gauges', name + '.csv')
        if not os.path.exists(f):
            return None
        rows = list(csv.reader(open(f)))[1:]
        return [(float(r[0]), float(r[1])) for r in rows if r[1] not in ('', 'nan', 'NaN')]
    te = max(t for t, _ in series('floor'))
    win = lambda s: [v for t, v in s if t >= te - 0.5]
    e = win(series('eta'))
    eta_g = sum(e) / len(e) if e else eta
    fl = win(series('floor'))
    zf = dp / 2
    ph = rho0 * g * (eta_g - zf)
    m = sum(fl) / len(fl)
    sd = math.sqrt(sum((x - m) ** 2 for x in fl) / len(fl))
    out.update({'gauge_eta_m': eta_g,
                'floor_panel_p_over_rho_g_H': m / (rho0 * g * H),
                'floor_panel_p_over_hydrostatic': m / ph,
                'floor_panel_std_over_rho_g_H': sd / (rho0 * g * H)})
    sd_ = win(series('side'))
    if sd_:
        zs = H / 4
        ms = sum(sd_) / len(sd_)
        out['side_panel_p_over_hydrostatic'] = ms / (rho0 * g * (eta_g - zs))
    print(json.dumps(out))

main()
