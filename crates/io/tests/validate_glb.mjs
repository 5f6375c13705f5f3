// Validates GLB files with the Khronos glTF validator (npm package
// gltf-validator, installed with `npm install --prefix tools/node gltf-validator`
// from the repository root). Usage: node validate_glb.mjs FILE.glb...
// Prints one JSON line per file: issue counts, the messages, and the
// validator's summary info. Exits 2 if the package is missing.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const toolsNode = resolve(here, '..', '..', '..', 'tools', 'node');
let validator;
try {
  validator = createRequire(join(toolsNode, 'index.js'))('gltf-validator');
} catch (e) {
  console.error(`gltf-validator not found under ${toolsNode}: run \`npm install --prefix ${toolsNode} gltf-validator\` (${e.message})`);
  process.exit(2);
}

for (const file of process.argv.slice(2)) {
  const bytes = new Uint8Array(readFileSync(file));
  const report = await validator.validateBytes(bytes, { uri: file, maxIssues: 100 });
  const issues = report.issues;
  console.log(JSON.stringify({
    file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages.map((m) => `${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`),
    info: report.info,
  }));
}
