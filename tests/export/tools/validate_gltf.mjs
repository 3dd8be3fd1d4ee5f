// Runs Khronos' glTF validator on one file and prints a one-line JSON summary of its report:
//   node validate_gltf.mjs NODE_TOOLS_DIR FILE.glb|FILE.gltf
// NODE_TOOLS_DIR is where `npm install --prefix NODE_TOOLS_DIR gltf-validator` put it.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import path from 'node:path';

const [, , toolsDir, file] = process.argv;
if (!toolsDir || !file) {
  console.error('usage: node validate_gltf.mjs NODE_TOOLS_DIR FILE');
  process.exit(2);
}
const require = createRequire(path.resolve(toolsDir, 'node_modules') + '/');
const validator = require('gltf-validator');

const bytes = new Uint8Array(readFileSync(file));
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 0,  // report every issue
  // Everything an export writes is in the one file; any outside reference is itself a fault.
  externalResourceFunction: (uri) => Promise.reject(new Error(`external resource ${uri}`)),
});
const issues = report.issues;
console.log(JSON.stringify({
  validatorVersion: report.validatorVersion,
  numErrors: issues.numErrors,
  numWarnings: issues.numWarnings,
  numInfos: issues.numInfos,
  numHints: issues.numHints,
  messages: issues.messages.map((m) => ({ code: m.code, severity: m.severity, pointer: m.pointer, message: m.message })),
  info: report.info,
}));
