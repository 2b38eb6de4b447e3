#!/usr/bin/env node
// Validates binary glTF files with the Khronos glTF validator (npm
// gltf-validator, which Utilities/setup.sh installs into the build folder):
//   node validate.js NODE_MODULES FILE.glb...
// Prints each file's counts and messages; exits 1 when any file has an error
// or a warning (infos and hints are printed, not counted against it).
'use strict';
const fs = require('fs');
const path = require('path');

const [modules, ...files] = process.argv.slice(2);
if (!modules || files.length === 0) {
  console.error('usage: validate.js NODE_MODULES FILE.glb...');
  process.exit(2);
}
const validator = require(path.resolve(modules, 'gltf-validator'));

(async () => {
  let failed = 0;
  for (const file of files) {
    let report;
    try {
      report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { uri: path.basename(file) });
    } catch (error) {
      console.error(`${file}: the validator failed: ${error}`);
      failed += 1;
      continue;
    }
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
      `${issues.numInfos} infos, ${issues.numHints} hints`);
    for (const message of issues.messages) {
      console.log(`  [${['error', 'warning', 'info', 'hint'][message.severity]}] ${message.code}: ` +
        `${message.message} (${message.pointer || message.offset || ''})`);
    }
    if (issues.numErrors > 0 || issues.numWarnings > 0) {
      failed += 1;
    }
  }
  process.exit(failed ? 1 : 0);
})();
