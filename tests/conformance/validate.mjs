// The Khronos glTF validator's report for one file, as JSON on stdout:
//   node validate.mjs FILE
// {"numErrors", "numWarnings", "messages": [{"code", "severity", "pointer", "message"}]}
import { readFileSync } from 'node:fs';
import * as path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
    process.stderr.write('usage: node validate.mjs FILE\n');
    process.exit(2);
}
const folder = path.dirname(path.resolve(file));
validator
    .validateBytes(new Uint8Array(readFileSync(file)), {
        uri: path.basename(file),
        maxIssues: 1000,
        externalResourceFunction: (uri) =>
            new Promise((resolve, reject) => {
                try {
                    resolve(new Uint8Array(readFileSync(path.join(folder, decodeURIComponent(uri)))));
                } catch (error) {
                    reject(error.toString());
                }
            }),
    })
    .then((report) => {
        const { numErrors, numWarnings, messages } = report.issues;
        process.stdout.write(JSON.stringify({ numErrors, numWarnings, messages }) + '\n');
    })
    .catch((error) => {
        process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
        process.exit(1);
    });
