// The web viewer's speed (scripts/bench-web.sh runs this; numbers go to stdout as tables):
//  1. solver runtime in the page (weecbs_bench_solve: Solver::solve() with no UI or trace,
//     the page's own build) against the native CLI (build/core/weecbs) on the same instances;
//  2. page load time (navigation to the first frames);
//  3. frame time with a large trace (~100k CT nodes, ~1M pops) opened through the file picker.
// usage: node bench.mjs [--repeats N] [--native PATH] [--skip-solver] [--skip-load] [--skip-trace]
//                       [--trace FILE.json] [--out DIR]
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve, launch, waitForFrames, waitForState, benchDir } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const argv = process.argv.slice(2);
const opt = (name, dflt) => { const i = argv.indexOf(name); return i >= 0 ? argv[i + 1] : dflt; };
const flag = (name) => argv.includes(name);
const repeats = Number(opt('--repeats', '5'));
const native = opt('--native', path.join(root, 'build/core/weecbs'));
const outDir = opt('--out', path.join(root, 'build-web-bench'));
mkdirSync(outDir, { recursive: true });
const bench = benchDir();

import { cases } from './bench-cases.mjs';

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const f3 = (x) => x.toFixed(3);

const gnuTime = existsSync('/usr/bin/time') ? '/usr/bin/time' : null;

// Native: the CLI's runtime_s (wall, inside the solver) and the process's CPU time (user + sys,
// both BFS threads) from GNU time.
function nativeSolve(c, mapPath, scenPath) {
  const csv = path.join(outDir, 'native.stats.csv');
  rmSync(csv, { force: true });  // --stats appends
  const args = ['-m', mapPath, '-a', scenPath, '-k', String(c.k), ...c.flags.split(' '), '-t', '600', '--quiet', '--stats', csv];
  const r = gnuTime ? spawnSync(gnuTime, ['-f', 'cpu %U %S', native, ...args], { encoding: 'utf8' })
                    : spawnSync(native, args, { encoding: 'utf8' });
  if (r.status !== 0 && r.status !== 3) throw new Error(`${native} ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
  const [h, row] = readFileSync(csv, 'utf8').trim().split('\n').map((l) => l.split(','));
  const o = Object.fromEntries(h.map((k, i) => [k, row[i]]));
  const m = /cpu ([\d.]+) ([\d.]+)/.exec(r.stderr || '');
  return { status: o.status, cost: Number(o.cost), runtime_s: Number(o.runtime_s), preprocess_s: Number(o.preprocess_s),
           hl_expanded: Number(o.hl_expanded), cpu_s: m ? Number(m[1]) + Number(m[2]) : NaN };
}

// Page: weecbs_bench_solve's runtime_s and the renderer process's CPU time around the call
// (CDP SystemInfo.getProcessInfo, 10 ms resolution): wall time alone says little on a shared
// machine.
async function webSolve(page, cdp, c, m, s) {
  const info = async () => (await cdp.send('SystemInfo.getProcessInfo')).processInfo.filter((p) => p.type === 'renderer');
  const a = await info();
  const w = await page.evaluate(({ m, s, k, f }) => window.weecbsBenchSolve('/bench/' + m, '/bench/' + s, k, f), { m, s, k: c.k, f: c.flags });
  const b = await info();
  if (w.error) throw new Error(`page: ${w.error}`);
  w.cpu_s = Math.max(...b.map((p) => p.cpuTime - ((a.find((q) => q.id === p.id) || {}).cpuTime || 0)));
  return w;
}

async function solverBench(browser, page) {
  if (!bench) { console.log('solver benchmark: no MovingAI data (WEECBS_BENCH_DIR): skipped'); return; }
  if (!existsSync(native)) { console.log(`solver benchmark: ${native} not built: skipped`); return; }
  const cdp = await browser.newBrowserCDPSession();
  console.log(`\n## Solver: the page (Chromium, the page's own wasm build) vs native (${path.relative(root, native)}), best of ${repeats} interleaved runs after one warm-up`);
  console.log('CPU = process CPU seconds (native: user + sys of the CLI, both preprocessing threads; web: the page\'s renderer process); ' +
              'wall = Solver::solve() wall time (runtime_s, preprocessing included)\n');
  console.log('| instance | k | flags | status | CT exp. | native CPU s | web CPU s | CPU web/native | native wall s | web wall s | wall web/native |');
  console.log('|---|---|---|---|---|---|---|---|---|---|---|');
  const rows = [];
  for (const c of cases) {
    const mapPath = path.join(bench, 'maps', c.map + '.map');
    const scenPath = path.join(bench, 'scen-random', c.map + '-random-1.scen');
    const m = path.basename(mapPath), s = path.basename(scenPath);
    await page.evaluate(({ m, s, mb, sb }) => {
      Module.FS.mkdirTree('/bench');
      Module.FS.writeFile('/bench/' + m, new Uint8Array(mb));
      Module.FS.writeFile('/bench/' + s, new Uint8Array(sb));
    }, { m, s, mb: [...readFileSync(mapPath)], sb: [...readFileSync(scenPath)] });
    await webSolve(page, cdp, c, m, s);  // warm-up: the engine compiles hot functions again (tier-up)
    const nat = [], web = [];
    for (let i = 0; i < repeats; ++i) {
      nat.push(nativeSolve(c, mapPath, scenPath));
      web.push(await webSolve(page, cdp, c, m, s));
    }
    if (nat[0].cost !== web[0].cost || nat[0].hl_expanded !== web[0].hl_expanded)
      console.log(`  (!) ${c.map} k=${c.k} ${c.flags}: native cost ${nat[0].cost}, ${nat[0].hl_expanded} expansions; web cost ${web[0].cost}, ${web[0].hl_expanded} expansions`);
    // the minimum: the run least disturbed by other processes on a shared machine
    const best = (xs) => Math.min(...xs);
    const r = { nc: best(nat.map((x) => x.cpu_s)), wc: best(web.map((x) => x.cpu_s)),
                nw: best(nat.map((x) => x.runtime_s)), ww: best(web.map((x) => x.runtime_s)) };
    rows.push(r);
    console.log(`| ${c.map} | ${c.k} | \`${c.flags}\` | ${web[0].status} | ${web[0].hl_expanded} | ${f3(r.nc)} | ${f3(r.wc)} | ` +
                `${(r.wc / r.nc).toFixed(2)}x | ${f3(r.nw)} | ${f3(r.ww)} | ${(r.ww / r.nw).toFixed(2)}x |`);
  }
  const geo = (xs) => Math.exp(xs.reduce((a, x) => a + Math.log(x), 0) / xs.length);
  console.log(`\ngeometric mean web/native: CPU ${geo(rows.map((r) => r.wc / r.nc)).toFixed(2)}x, wall ${geo(rows.map((r) => r.ww / r.nw)).toFixed(2)}x`);
  await cdp.detach();
}

async function loadBench(browser, url) {
  console.log(`\n## Page load (fresh context each time, served from 127.0.0.1), ${repeats + 2} loads`);
  const rows = [];
  for (let i = 0; i < repeats + 2; ++i) {
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await ctx.newPage();
    const t0 = Date.now();
    await page.goto(url);
    await waitForFrames(page, 1, 60000);
    const first = Date.now() - t0;
    const nav = await page.evaluate(() => {
      const n = performance.getEntriesByType('navigation')[0];
      const r = performance.getEntriesByType('resource');
      const wasm = r.find((e) => e.name.endsWith('.wasm'));
      return { dom: n.domContentLoadedEventEnd, wasmEnd: wasm ? wasm.responseEnd : 0, bytes: r.reduce((a, e) => a + (e.transferSize || e.encodedBodySize || 0), 0) };
    });
    rows.push({ first, ...nav });
    await ctx.close();
  }
  console.log('| load | first frame (ms after goto) | DOMContentLoaded (ms) | .wasm fetched (ms) |');
  console.log('|---|---|---|---|');
  rows.forEach((r, i) => console.log(`| ${i + 1} | ${r.first} | ${r.dom.toFixed(0)} | ${r.wasmEnd.toFixed(0)} |`));
  console.log(`median first frame: ${median(rows.map((r) => r.first))} ms`);
}

function bigTrace() {
  const given = opt('--trace', '');
  if (given) return given;
  const file = path.join(outDir, 'random-32-32-20-k100-ecbs-w1.01-n100000.trace.json');
  if (existsSync(file)) return file;
  if (!bench || !existsSync(native)) return null;
  console.log(`\n(writing the large trace ${file} with the native CLI: about a minute)`);
  const args = ['-m', path.join(bench, 'maps/random-32-32-20.map'), '-a', path.join(bench, 'scen-random/random-32-32-20-random-1.scen'),
                '-k', '100', '--high-level', 'ecbs', '-w', '1.01', '--node-limit', '100000', '--trace-pops', '10', '-t', '600',
                '--quiet', '--trace', file];
  const r = spawnSync(native, args, { encoding: 'utf8', stdio: ['ignore', 'ignore', 'inherit'] });
  if (r.status !== 0 && r.status !== 3) throw new Error(`trace: exit ${r.status}`);
  return file;
}

async function frames(page, label, ms, action) {
  await page.evaluate(() => window.weecbsFrameStats(true));
  await page.evaluate(() => {
    const w = { gaps: [], last: performance.now(), on: true };
    window.__fw = w;
    const tick = (t) => { w.gaps.push(t - w.last); w.last = t; if (w.on) requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
  const end = Date.now() + ms;
  while (Date.now() < end) { if (action) await action(); else await page.waitForTimeout(100); }
  const raf = await page.evaluate(() => {
    const w = window.__fw; w.on = false;
    const g = w.gaps.slice(1).sort((a, b) => a - b);
    const q = (p) => g[Math.min(g.length - 1, Math.floor(p * g.length))] || 0;
    return { n: g.length, p50: q(0.5), p95: q(0.95), max: g[g.length - 1] || 0 };
  });
  const f = await page.evaluate(() => window.weecbsFrameStats(false));
  console.log(`| ${label} | ${f.frames} | ${f.p50_ms.toFixed(1)} | ${f.p95_ms.toFixed(1)} | ${f.max_ms.toFixed(1)} | ${raf.p50.toFixed(1)} | ${raf.p95.toFixed(1)} | ${raf.max.toFixed(1)} |`);
}

async function traceBench(browser, url) {
  const file = bigTrace();
  if (!file) { console.log('large trace: no data or native CLI: skipped'); return; }
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await ctx.newPage();
  await page.goto(url);
  await waitForFrames(page, 3, 60000);
  console.log(`\n## A large trace in the page: ${path.basename(file)} (${(statSync(file).size / 1048576).toFixed(0)} MB)`);
  console.log('app frame = one main-loop iteration in C++ (events, UI, GL calls); rAF gap = time between frames as the page sees it\n');
  console.log('| situation | app frames | app p50 ms | app p95 ms | app max ms | rAF p50 ms | rAF p95 ms | rAF max ms |');
  console.log('|---|---|---|---|---|---|---|---|');
  await frames(page, 'empty viewer, idle (baseline)', 2000);
  const t0 = Date.now();
  await page.setInputFiles('#file-input', file);
  const s = await waitForState(page, 's.run !== null && !s.solving || s.error !== ""', 600000);
  const load = Date.now() - t0;
  if (s.error) throw new Error(s.error);
  const mem = await page.evaluate(() => Module.HEAPU8.length);
  await frames(page, `trace loaded (${s.run.nodes} CT nodes), idle, tree fitted`, 3000);
  await page.mouse.click(5, 400);
  await frames(page, '`n` pressed every 50 ms (selection + node detail)', 3000, async () => { await page.keyboard.press('n'); await page.waitForTimeout(50); });
  const ct = s.ui.ct_canvas;
  await frames(page, 'CT view panned (drag)', 3000, async () => {
    await page.mouse.move(ct.x + ct.w / 2, ct.y + ct.h / 2);
    await page.mouse.down();
    await page.mouse.move(ct.x + ct.w / 2 + 80, ct.y + ct.h / 2 + 30, { steps: 5 });
    await page.mouse.up();
  });
  await page.keyboard.press('End');
  await page.keyboard.press('Space');
  await frames(page, 'map playing the solution (100 agents)', 3000);
  console.log(`\nload through the picker: ${load} ms until the run was shown (read + FS write + parse + layout); wasm heap after: ${(mem / 1048576).toFixed(0)} MB`);
  await ctx.close();
}

const { server, url } = await serve();
const browser = await launch();
try {
  if (!flag('--skip-solver')) {
    const page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
    await page.goto(url);
    await waitForFrames(page, 2, 60000);
    await solverBench(browser, page);
    await page.context().close();
  }
  if (!flag('--skip-load')) await loadBench(browser, url);
  if (!flag('--skip-trace')) await traceBench(browser, url);
} finally {
  await browser.close();
  server.close();
}
