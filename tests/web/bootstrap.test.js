// The hosted build (.github/workflows/pages.yml) sets up through scripts/bootstrap.sh, the one list
// of what the build needs: it runs on Debian 12 (what bootstrap sets up), calls bootstrap --site
// before `vite build`, installs no package of its own, and bootstrap's site packages hold every
// Debian package the wasm build (scripts/build-wasm.sh) reads from.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { root } from './helpers.js';

// The workflow without its comments.
const workflow = readFileSync(join(root, '.github/workflows/pages.yml'), 'utf8').replace(/(^|\s)#.*$/gm, '');
const buildWasm = readFileSync(join(root, 'scripts/build-wasm.sh'), 'utf8');

// bootstrap's APT_PACKAGES as bash reads them (comments and line breaks as bash has them).
function aptPackages() {
  const script = `eval "$(sed -n '/^APT_PACKAGES=(/,/^)/p' scripts/bootstrap.sh)"; printf '%s\\n' "\${APT_PACKAGES[@]}"`;
  return execFileSync('bash', ['-c', script], { cwd: root, encoding: 'utf8' }).trim().split('\n').map((entry) => {
    const [purpose, name] = entry.split(':');
    return { purpose, name };
  });
}

// The Debian packages that own a path, from dpkg's database ("pkg1, pkg2: /path").
function owners(path) {
  const line = execFileSync('dpkg', ['-S', path], { encoding: 'utf8' }).trim().split('\n')[0];
  return line.slice(0, line.lastIndexOf(': ')).split(', ').map((p) => p.replace(/:.*$/, ''));
}

function commandPath(name) {
  return execFileSync('bash', ['-c', `command -v ${name}`], { encoding: 'utf8' }).trim();
}

// The build job's steps, in order: each `run:` command and each `uses:` action.
function buildSteps() {
  const job = workflow.slice(workflow.indexOf('\n  build:'), workflow.indexOf('\n  deploy:'));
  return [...job.matchAll(/^\s+(?:- )?(run|uses): (.+)$/gm)].map(([, kind, what]) => ({ kind, what: what.trim() }));
}

describe('the hosted build and the bootstrap', () => {
  it('every package in bootstrap is PURPOSE:NAME, and some are for the site', () => {
    const packages = aptPackages();
    expect(packages.length).toBeGreaterThan(5);
    for (const { purpose, name } of packages) {
      expect(purpose).toMatch(/^[a-z]+$/);
      expect(name).toMatch(/^[a-z0-9][a-z0-9+.-]+$/);
    }
    expect(packages.filter((p) => p.purpose === 'site').length).toBeGreaterThan(0);
  });

  it("runs in Debian 12, bootstrap's system", () => {
    expect(workflow).toMatch(/^\s+container: (image: )?debian:(bookworm|12)\s*$/m);
  });

  it('sets up through scripts/bootstrap.sh --site, then runs vite build', () => {
    const runs = buildSteps().filter((s) => s.kind === 'run').map((s) => s.what);
    const bootstrap = runs.findIndex((r) => /^bash scripts\/bootstrap\.sh --site$/.test(r));
    const vite = runs.findIndex((r) => /\bvite build\b/.test(r));
    expect(bootstrap).toBeGreaterThanOrEqual(0);
    expect(vite).toBeGreaterThan(bootstrap);
  });

  it('installs no package of its own', () => {
    expect(workflow).not.toMatch(/\bapt(-get)?\b|\bdpkg\b|\bnpm (ci|install|i)\b/);
  });

  it("bootstrap's site packages hold every Debian package the wasm build reads from", () => {
    const site = new Set(aptPackages().filter((p) => p.purpose === 'site').map((p) => p.name));
    // The headers build-wasm.sh links in (fast_float, Eigen), the commands it runs, and the
    // generator CMake drives (make).
    const headers = [...buildWasm.matchAll(/\/usr\/include\/[\w./-]+/g)].map((m) => m[0]);
    expect(headers).toEqual(expect.arrayContaining(['/usr/include/fast_float', '/usr/include/eigen3/Eigen']));
    expect(buildWasm).toMatch(/^emcmake cmake /m);
    const paths = [...new Set(headers), ...['emcmake', 'cmake', 'make'].map(commandPath)];
    const unlisted = paths.map((path) => ({ path, owners: owners(path) }))
      .filter((o) => !o.owners.some((p) => site.has(p)))
      .map((o) => `${o.path} (${o.owners.join(', ')})`);
    expect(unlisted).toEqual([]);
    for (const p of ['emscripten', 'libeigen3-dev', 'libfast-float-dev', 'cmake', 'make']) expect(site).toContain(p);
  });
});
