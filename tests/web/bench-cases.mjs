// The solver benchmark's instances (bench.mjs, bench-variants.mjs): MovingAI maps with their
// -random-1 scen; deterministic work (node limits, no time limit that binds), 0.2-2 s of CPU natively.
export const cases = [
  { map: 'random-32-32-20', k: 100, flags: '--high-level eecbs -w 1.2' },
  { map: 'random-32-32-20', k: 150, flags: '--high-level ecbs -w 1.1 --node-limit 1000' },
  { map: 'random-32-32-20', k: 100, flags: '--high-level cbs --node-limit 1500' },
  { map: 'random-32-32-10', k: 200, flags: '--high-level eecbs -w 1.1 --node-limit 1000' },
  { map: 'random-32-32-20', k: 150, flags: '--high-level eecbs --low-level wf -w 2 --r 5 --wh 2' },
  { map: 'ht_chantry', k: 200, flags: '--high-level eecbs -w 1.2' },
  { map: 'den520d', k: 300, flags: '--high-level eecbs -w 1.2' },
  { map: 'Paris_1_256', k: 400, flags: '--high-level eecbs -w 1.2' },
];
