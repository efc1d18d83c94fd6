// Runs the Khronos glTF-Validator (npm package gltf-validator) on one .glb/.gltf and prints
// "errors N warnings M" plus every error message; exit 0 when there are no errors.
//   node validate.js VALIDATOR_PACKAGE_DIR FILE
const fs = require('fs');
const path = require('path');
const validator = require(process.argv[2]);
const file = process.argv[3];
validator
    .validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) =>
          new Promise((resolve, reject) => {
            fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)),
                        (err, data) => (err ? reject(err) : resolve(new Uint8Array(data))));
          }),
    })
    .then((report) => {
      const issues = report.issues;
      console.log(`errors ${issues.numErrors} warnings ${issues.numWarnings}`);
      for (const m of issues.messages)
        if (m.severity <= 1) console.log(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
      process.exit(issues.numErrors > 0 ? 1 : 0);
    })
    .catch((error) => {
      console.log(`validator failed: ${error}`);
      process.exit(2);
    });
