// CPU time and minor page faults of one Chromium's processes, by process type (browser, gpu-process,
// renderer, ...), from /proc: what a frame costs in each process, which a loaded machine changes
// far less than it changes frames per second. Linux only; null elsewhere.
import { readFileSync, readdirSync } from 'node:fs';

const TICK_MS = 10; // USER_HZ is 100 on Linux

function readProc(pid) {
  try {
    const st = readFileSync(`/proc/${pid}/stat`, 'utf8');
    const f = st.slice(st.lastIndexOf(')') + 2).split(' ');
    const cmd = readFileSync(`/proc/${pid}/cmdline`, 'utf8');
    return { pid: Number(pid), ppid: Number(f[1]), faults: Number(f[7]), cpu: (Number(f[11]) + Number(f[12])) * TICK_MS, cmd };
  } catch {
    return null; // gone meanwhile
  }
}

// A flag to launch Chromium with, so that its processes can be found among other browsers'.
export const markFlag = () => `--sixdof-bench-${process.pid}-${Date.now()}`;

// { [type]: { cpu (ms), faults } } summed over the browser launched with `mark` and its descendants.
export function sampleProcs(mark) {
  let all;
  try {
    all = readdirSync('/proc').filter((d) => /^\d+$/.test(d)).map(readProc).filter(Boolean);
  } catch {
    return null;
  }
  const mine = new Set(all.filter((p) => p.cmd.includes(mark) && !p.cmd.includes('--type=')).map((p) => p.pid));
  if (!mine.size) return null;
  for (let grew = true; grew; ) {
    grew = false;
    for (const p of all) if (!mine.has(p.pid) && mine.has(p.ppid)) mine.add(p.pid), (grew = true);
  }
  const by = {};
  for (const p of all) {
    if (!mine.has(p.pid)) continue;
    const type = (p.cmd.match(/--type=([a-z-]+)/) ?? [null, 'browser'])[1];
    const t = (by[type] ??= { cpu: 0, faults: 0 });
    t.cpu += p.cpu;
    t.faults += p.faults;
  }
  return by;
}

// Per frame between two samples: { gpu, renderer (CPU ms), gpuFaults } over `frames` frames.
export function perFrame(a, b, frames) {
  if (!a || !b || !frames) return null;
  const d = (type, k) => ((b[type]?.[k] ?? 0) - (a[type]?.[k] ?? 0)) / frames;
  return { gpu: d('gpu-process', 'cpu'), renderer: d('renderer', 'cpu'), gpuFaults: d('gpu-process', 'faults') };
}
