// Bundles the dashboard (src/main.ts -> app.js) and copies index.html and style.css.
//   ROOMWISE_WEB_SRC  folder holding src/, index.html, style.css (default: this file's folder)
//   ROOMWISE_WEB_OUT  output folder (default: ../build/web/dist, what `make` serves)
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const src = resolve(process.env.ROOMWISE_WEB_SRC || here);
const out = resolve(process.env.ROOMWISE_WEB_OUT || join(here, '..', 'build', 'web', 'dist'));
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(src, 'src', 'main.ts')],
  bundle: true,
  format: 'esm',
  target: ['es2022'],
  minify: true,
  sourcemap: true,
  outfile: join(out, 'app.js'),
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) copyFileSync(join(src, f), join(out, f));
console.log(`dashboard built into ${out}`);
