// Builds the dashboard:
//   1. generates the API's TypeScript types and their JSON decoders from proto/roomwise/v1 with
//      ts-proto (a protoc plugin) into <this folder>/gen, in the proto3 JSON mapping the REST
//      gateway speaks: lowerCamelCase, enums by name, int64 and Timestamps as strings. Each
//      message's fromJSON fills the defaults proto3 JSON leaves out (0, "", false, [], the
//      enum's first value), so the dashboard never reads an undefined scalar;
//   2. type-checks src/main.ts against them with tsc (strict; a mismatch fails the build);
//   3. bundles src/main.ts -> app.js with esbuild and copies index.html and style.css.
//   ROOMWISE_WEB_SRC         folder holding src/, index.html, style.css (default: this file's folder)
//   ROOMWISE_WEB_OUT         output folder (default: ../build/web/dist, what `make` serves)
//   ROOMWISE_PROTO_DIR       the repository's proto/ folder (default: ../proto from the source)
//   ROOMWISE_GOOGLEAPIS_DIR  folder holding google/api/annotations.proto
//   ROOMWISE_PROTOC          protoc (default: protoc on the PATH)
import { build } from 'esbuild';
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const src = resolve(process.env.ROOMWISE_WEB_SRC || here);
const out = resolve(process.env.ROOMWISE_WEB_OUT || join(here, '..', 'build', 'web', 'dist'));
const protoDir = resolve(process.env.ROOMWISE_PROTO_DIR || join(src, '..', 'proto'));
const googleapis = process.env.ROOMWISE_GOOGLEAPIS_DIR || '/usr/share/gocode/src/github.com/gogo/googleapis';
const protoc = process.env.ROOMWISE_PROTOC || 'protoc';
const bin = (name) => join(here, 'node_modules', '.bin', name);

// 1. The API's types.
const gen = join(here, 'gen');
rmSync(gen, { recursive: true, force: true });
mkdirSync(gen, { recursive: true });
const api = join(protoDir, 'roomwise', 'v1');
const protos = readdirSync(api).filter((f) => f.endsWith('.proto')).map((f) => join(api, f));
execFileSync(protoc, [
  `--plugin=protoc-gen-ts_proto=${bin('protoc-gen-ts_proto')}`,
  `-I${protoDir}`, `-I${googleapis}`, '-I/usr/include',
  `--ts_proto_out=${gen}`,
  '--ts_proto_opt=outputEncodeMethods=false,outputJsonMethods=from-only,outputPartialMethods=false,' +
    'snakeToCamel=true,stringEnums=true,useDate=string,forceLong=string,outputServices=false,' +
    'esModuleInterop=true',
  ...protos,
], { stdio: 'inherit' });

// 2. The type check: main.ts imports the generated types as '@api/<file>'.
const tsconfig = join(here, 'tsconfig.check.json');
writeFileSync(tsconfig, JSON.stringify({
  compilerOptions: {
    strict: true, noEmit: true, target: 'es2022', module: 'es2022', moduleResolution: 'bundler',
    lib: ['es2022', 'dom', 'dom.iterable'], skipLibCheck: true, noUnusedLocals: true,
    baseUrl: here, paths: { '@api/*': [join(gen, 'roomwise', 'v1', '*')] },
  },
  files: [join(src, 'src', 'main.ts')],
}, null, 2));
execFileSync(bin('tsc'), ['-p', tsconfig], { stdio: 'inherit' });

// 3. The bundle, with the generated decoders ('@api/<file>' is <gen>/roomwise/v1/<file>.ts).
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
  alias: { '@api': join(gen, 'roomwise', 'v1') },
});
for (const f of ['index.html', 'style.css']) copyFileSync(join(src, f), join(out, f));
console.log(`dashboard type-checked against proto/roomwise/v1 and built into ${out}`);
