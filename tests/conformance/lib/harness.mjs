// The request/response protocol between the C++ conformance tests and the Node scripts:
// `node <script>.mjs request.json response.json`. The script reads the request, computes
// three.js's answer and writes it as JSON. Any error goes to stderr with exit code 1, so
// the C++ side fails with that message instead of comparing against nothing.
import { readFileSync, writeFileSync } from 'node:fs';

// JSON cannot carry NaN or infinities; a non-finite number is an error, not a silent null.
function checkFinite(key, value) {
    if (typeof value === 'number' && !Number.isFinite(value))
        throw new Error(`three.js produced a non-finite number (${value}) at "${key}"`);
    return value;
}

// Runs `handler(request)` (may be async) and writes what it returns as the response.
export async function serve(handler) {
    const [requestFile, responseFile] = process.argv.slice(2);
    if (!requestFile || !responseFile) {
        process.stderr.write(`usage: node ${process.argv[1]} request.json response.json\n`);
        process.exit(2);
    }
    try {
        const request = JSON.parse(readFileSync(requestFile, 'utf8'));
        const response = await handler(request);
        writeFileSync(responseFile, JSON.stringify(response, checkFinite));
    } catch (error) {
        process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
        process.exit(1);
    }
}

// Float64Array (or any array-like) to a plain array for JSON.
export const plain = (array) => Array.from(array);
