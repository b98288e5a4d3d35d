// The solver's wasm under other compile flags (scripts/bench-web.sh --variants): the `weecbs`
// CLI built for the browser (tests/web/wasm-bench) in build-web-bench/<variant>/, run in
// Chromium (callMain on a blank page; the instance in the wasm FS) on bench.mjs's instances,
// against the native CLI. Times: the solver's runtime_s (wall) and the renderer's CPU time.
// usage: node bench-variants.mjs --native PATH --out DIR [--repeats N] VARIANT...
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { serve, launch, benchDir } from './harness.mjs';
import { cases } from './bench-cases.mjs';

const argv = process.argv.slice(2);
const opt = (name) => { const i = argv.indexOf(name); const v = i >= 0 ? argv[i + 1] : undefined; if (i >= 0) argv.splice(i, 2); return v; };
const native = opt('--native');
const out = opt('--out');
const repeats = Number(opt('--repeats') || '3');
const variants = argv.filter((v) => existsSync(path.join(out, v, 'weecbs-cli.wasm')));
const bench = benchDir();
if (!bench) { console.log('variants: no MovingAI data: skipped'); process.exit(0); }

const instancePaths = (c) => [path.join(bench, 'maps', c.map + '.map'), path.join(bench, 'scen-random', c.map + '-random-1.scen')];
const cliArgs = (c, m, s, csv) => ['-m', m, '-a', s, '-k', String(c.k), ...c.flags.split(' '), '-t', '600', '--quiet', '--stats', csv];

function nativeRun(c) {
  const csv = path.join(out, 'variant.stats.csv');
  rmSync(csv, { force: true });
  const [m, s] = instancePaths(c);
  const r = spawnSync('/usr/bin/time', ['-f', 'cpu %U %S', native, ...cliArgs(c, m, s, csv)], { encoding: 'utf8' });
  if (r.status !== 0 && r.status !== 3) throw new Error(`native: exit ${r.status}\n${r.stderr}`);
  const [h, row] = readFileSync(csv, 'utf8').trim().split('\n').map((l) => l.split(','));
  const o = Object.fromEntries(h.map((k, i) => [k, row[i]]));
  const t = /cpu ([\d.]+) ([\d.]+)/.exec(r.stderr);
  return { wall: Number(o.runtime_s), cpu: Number(t[1]) + Number(t[2]), exp: Number(o.hl_expanded) };
}

writeFileSync(path.join(out, 'index.html'), `<!doctype html><meta charset="utf-8"><script>
var Module = { noInitialRun: true, noExitRuntime: true, print: function () {}, printErr: function (t) { console.log(t); },
               onRuntimeInitialized: function () { window.cliReady = true; } };
var s = document.createElement('script'); s.src = new URLSearchParams(location.search).get('v') + '/weecbs-cli.js';
document.head.appendChild(s);
</script>`);

const { server, url } = await serve(out);
const browser = await launch();
const cdp = await browser.newBrowserCDPSession();
const renderers = async () => (await cdp.send('SystemInfo.getProcessInfo')).processInfo.filter((p) => p.type === 'renderer');

async function webRun(page, c) {
  const a = await renderers();
  const r = await page.evaluate((args) => {
    try { Module.FS.unlink('/s.csv'); } catch (e) { /* first run */ }
    const code = Module.callMain(args);
    const [h, row] = Module.FS.readFile('/s.csv', { encoding: 'utf8' }).trim().split('\n').map((l) => l.split(','));
    const o = Object.fromEntries(h.map((k, i) => [k, row[i]]));
    return { code, wall: Number(o.runtime_s), exp: Number(o.hl_expanded) };
  }, cliArgs(c, '/m.map', '/s.scen', '/s.csv'));
  const b = await renderers();
  r.cpu = Math.max(...b.map((p) => p.cpuTime - ((a.find((q) => q.id === p.id) || {}).cpuTime || 0)));
  return r;
}

const cols = ['native', ...variants];
console.log(`\n## The solver's wasm under other compile flags, in Chromium (the CLI, callMain), best of ${repeats} after a warm-up`);
console.log('wall = runtime_s inside the solver; cpu = process CPU seconds (native: user + sys; web: the renderer)\n');
console.log(`| instance | k | flags | ${cols.map((c) => `${c} wall | ${c} cpu`).join(' | ')} |`);
console.log(`|---|---|---|${cols.map(() => '---|---|').join('')}`);
const ratios = Object.fromEntries(cols.map((v) => [v, { wall: [], cpu: [] }]));
try {
  for (const c of cases) {
    const [m, s] = instancePaths(c);
    const res = {};
    const pages = {};
    for (const v of variants) {
      const page = await (await browser.newContext()).newPage();
      await page.goto(`${url}index.html?v=${v}`);
      await page.waitForFunction(() => window.cliReady, null, { timeout: 60000 });
      await page.evaluate(({ mb, sb }) => { Module.FS.writeFile('/m.map', new Uint8Array(mb)); Module.FS.writeFile('/s.scen', new Uint8Array(sb)); },
        { mb: [...readFileSync(m)], sb: [...readFileSync(s)] });
      await webRun(page, c);  // warm-up (tier-up)
      pages[v] = page;
    }
    for (let i = 0; i < repeats; ++i) {
      for (const v of cols) {
        const r = v === 'native' ? nativeRun(c) : await webRun(pages[v], c);
        const b = res[v] || (res[v] = { wall: Infinity, cpu: Infinity, exp: r.exp });
        b.wall = Math.min(b.wall, r.wall);
        b.cpu = Math.min(b.cpu, r.cpu);
      }
    }
    for (const v of variants) await pages[v].context().close();
    for (const v of cols) {
      ratios[v].wall.push(res[v].wall / res[cols[0]].wall);
      ratios[v].cpu.push(res[v].cpu / res[cols[0]].cpu);
    }
    console.log(`| ${c.map} | ${c.k} | \`${c.flags}\` | ${cols.map((v) => `${res[v].wall.toFixed(3)} | ${res[v].cpu.toFixed(2)}`).join(' | ')} |`);
  }
  const geo = (xs) => Math.exp(xs.reduce((a, x) => a + Math.log(x), 0) / xs.length);
  console.log(`\nrelative to native (geometric mean over the instances): ` +
              variants.map((v) => `${v} cpu ${geo(ratios[v].cpu).toFixed(2)}x, wall ${geo(ratios[v].wall).toFixed(2)}x`).join('; '));
} finally {
  await browser.close();
  server.close();
}
