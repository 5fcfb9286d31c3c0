// Runs Khronos's glTF validator (npm package gltf-validator) on each GLB given; prints each file's
// counts and its first errors; exits 1 when any file has an error. GLTF_VALIDATOR: the package folder.
'use strict';
const fs = require('fs');
const validator = require(process.env.GLTF_VALIDATOR);

async function main(files) {
  let failed = 0;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), { maxIssues: 0 });
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ${issues.numInfos} infos, ` +
                `${issues.numHints} hints (gltf-validator ${report.validatorVersion})`);
    for (const m of issues.messages.filter((m) => m.severity === 0).slice(0, 10)) {
      console.log(`  error ${m.code} at ${m.pointer || '-'}: ${m.message}`);
    }
    if (issues.numErrors > 0) failed += 1;
  }
  if (files.length === 0) {
    console.log('no GLB files given');
    return 1;
  }
  return failed > 0 ? 1 : 0;
}

main(process.argv.slice(2)).then((code) => process.exit(code), (error) => {
  console.error(error);
  process.exit(2);
});
