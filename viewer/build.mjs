// Bundles src/main.js (with three.js) into dist/viewer.js, one IIFE file that `mpyr view` inlines
// into self-contained HTML. Usage: node build.mjs [outfile]; deterministic for fixed versions.
import * as esbuild from 'esbuild';

const outfile = process.argv[2] || 'dist/viewer.js';
await esbuild.build({
  entryPoints: [new URL('./src/main.js', import.meta.url).pathname],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  legalComments: 'eof',
  outfile,
  logLevel: 'warning',
});
