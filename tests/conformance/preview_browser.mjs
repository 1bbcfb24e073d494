// The three.js preview in a real browser (docs/PREVIEW.md): `kinema-cli preview FILE
// --no-open --port 0` serves a file, Debian's chromium (headless, driven by playwright-core)
// opens the page, and at several times window.kinema.setTime poses the scene and
// window.kinema.pose() reads the nodes back from three.js; they must equal
// `kinema-cli sample --json` of the same file within 1e-5 (quaternions up to sign).
//   node preview_browser.mjs --cli KINEMA_CLI --source SOURCE_DIR --shared SHARED_DIR
// Exit status 77 (ctest SKIP_RETURN_CODE) only when /usr/bin/chromium is missing.
import { spawn, execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

const CHROMIUM = '/usr/bin/chromium';
const TOLERANCE = 1e-5;

function parseArgs(argv) {
    const args = {};
    for (let i = 0; i < argv.length; i += 2) args[argv[i].replace(/^--/, '')] = argv[i + 1];
    for (const key of ['cli', 'source', 'shared'])
        if (!args[key]) throw new Error('usage: node preview_browser.mjs --cli CLI --source DIR --shared DIR');
    return args;
}

// Starts the preview and resolves to { url, child } once its first stdout line arrives.
function startPreview(cli, file, extra) {
    return new Promise((resolve, reject) => {
        const child = spawn(cli, ['preview', file, '--no-open', '--port', '0', ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
        let out = '';
        let err = '';
        const timer = setTimeout(() => reject(new Error(`kinema-cli preview ${file}: no address within 30 s\n${err}`)), 30000);
        child.stderr.on('data', (d) => { err += d; });
        child.stdout.on('data', (d) => {
            out += d;
            const newline = out.indexOf('\n');
            if (newline >= 0) {
                clearTimeout(timer);
                resolve({ url: out.slice(0, newline), child });
            }
        });
        child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`kinema-cli preview ${file} exited (${code}) before its address:\n${err}`)); });
    });
}

function stopPreview(child) {
    return new Promise((resolve) => {
        if (child.exitCode !== null) return resolve(child.exitCode);
        child.removeAllListeners('exit');
        child.on('exit', (code, signal) => resolve(code ?? signal));
        child.kill('SIGTERM');
    });
}

function sample(cli, file, selector, times) {
    const out = execFileSync(cli, ['sample', file, ...selector, '--times', times.join(','), '--json'], { encoding: 'utf8', maxBuffer: 1 << 28 });
    return JSON.parse(out).clips[0];
}

// Largest difference between Kinema's entry (lists over times) and the page's poses.
function compare(label, kinema, poses, failures) {
    let worst = 0;
    const check = (what, a, b) => {
        if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) {
            failures.push(`${label} ${what}: kinema ${JSON.stringify(a)} three.js ${JSON.stringify(b)}`);
            return;
        }
        for (let i = 0; i < a.length; i++) {
            const d = Math.abs(a[i] - b[i]);
            worst = Math.max(worst, d);
            if (!(d <= TOLERANCE)) failures.push(`${label} ${what}[${i}]: kinema ${a[i]} three.js ${b[i]}`);
        }
    };
    poses.forEach((pose, k) => {
        const t = kinema.times[k];
        const kIndices = kinema.nodes.map((n) => n.index).join(',');
        const pIndices = pose.nodes.map((n) => n.index).join(',');
        if (kIndices !== pIndices) failures.push(`${label} t=${t}: kinema animates nodes ${kIndices}, the page ${pIndices}`);
        for (const node of kinema.nodes) {
            const p = pose.nodes.find((n) => n.index === node.index);
            if (!p) continue;
            const where = `${label} t=${t} node ${node.index} "${node.name}"`;
            if (p.name !== node.name) failures.push(`${where}: the page names it "${p.name}"`);
            check('translation', node.translation[k], p.translation);
            check('scale', node.scale[k], p.scale);
            const q = node.rotation[k];
            const dot = q.reduce((s, v, i) => s + v * p.rotation[i], 0);
            check('rotation', q, dot < 0 ? p.rotation.map((v) => -v) : p.rotation);
            if (node.weights || p.weights) check('weights', node.weights ? node.weights[k] : undefined, p.weights);
        }
    });
    return worst;
}

async function main() {
    const args = parseArgs(process.argv.slice(2));
    if (!existsSync(CHROMIUM)) {
        process.stdout.write(`SKIP: ${CHROMIUM} is missing (apt-get install chromium; make deps installs it)\n`);
        process.exit(77);
    }
    const demo = `${args.source}/resources/demo.kinema`;
    const samples = `${args.shared}/assets/khronos-samples`;
    // Each case: a file, the preview's options, and the entries of the page to check.
    const cases = [
        // With --graph the page lists the clips too: one server (one page load) for both.
        { file: demo, extra: ['--graph', 'nod_look_recipe'], graph: 'nod_look_recipe', entries: ['nod', 'look_around', 'switch_on'],
          times: [0, 0.25, 0.7, 1, 1.4, 2, 2.7, 3.5] },
        { file: `${samples}/AnimatedMorphCube.glb`, extra: [], times: [0, 0.3, 1.2, 2.5, 4] },
    ];
    const started = Date.now();
    const browser = await chromium.launch({ executablePath: CHROMIUM, headless: true, args: ['--no-sandbox', '--disable-gpu'] });
    const failures = [];
    process.stdout.write(`chromium started in ${Date.now() - started} ms\n`);
    // One page for every case (a new page costs seconds on a busy machine).
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    let url = '';
    let foreign = [];
    let errors = [];
    page.on('request', (r) => { if (!r.url().startsWith(url) && !/^(blob|data|about):/.test(r.url())) foreign.push(r.url()); });
    page.on('pageerror', (e) => errors.push(String(e)));
    try {
        for (const c of cases) {
            const caseStart = Date.now();
            const started = await startPreview(args.cli, c.file, c.extra);
            const child = started.child;
            url = started.url;
            foreign = [];
            errors = [];
            if (!/^http:\/\/127\.0\.0\.1:\d+\/$/.test(url)) failures.push(`${c.file}: first line "${url}" is not the address`);
            try {
                const g0 = Date.now();
                await page.goto(url);
                await page.waitForFunction(() => window.kinema !== undefined);
                await page.evaluate(() => window.kinema.ready);
                process.stdout.write(`  loaded in ${Date.now() - g0} ms\n`);
                const listed = await page.evaluate(() => window.kinema.entries());
                const clips = c.entries ?? listed.filter((e) => e.kind === 'clip').map((e) => e.name);
                const listedClips = listed.filter((e) => e.kind === 'clip').map((e) => e.name).join(',');
                if (listedClips !== clips.join(',')) failures.push(`${c.file}: the page lists clips ${listedClips}, expected ${clips}`);
                const names = [...clips.map((name) => ({ name, kind: 'clip' })), ...(c.graph ? [{ name: c.graph, kind: 'graph' }] : [])];
                for (const { name, kind } of names) {
                    const kinema = sample(args.cli, c.file, kind === 'graph' ? ['--graph', name] : ['--clip', name], c.times);
                    const t0 = Date.now();
                    const poses = await page.evaluate(([n, ts]) => ts.map((t) => window.kinema.setTime(t, n)), [name, c.times]);
                    const worst = compare(`${c.file} ${kind} "${name}"`, kinema, poses, failures);
                    process.stdout.write(`${c.file.split('/').pop()} ${kind} "${name}": ${kinema.nodes.length} nodes at ${c.times.length} times, largest difference ${worst.toExponential(2)} (${Date.now() - t0} ms)\n`);
                }
            } finally {
                await page.goto('about:blank');
                const code = await stopPreview(child);
                if (code !== 0) failures.push(`${c.file}: kinema-cli preview exited with ${code} on SIGTERM, not 0`);
            }
            process.stdout.write(`  (${Date.now() - caseStart} ms with the server)\n`);
            if (foreign.length) failures.push(`${c.file}: the page requested from elsewhere: ${foreign.join(', ')}`);
            if (errors.length) failures.push(`${c.file}: page errors: ${errors.join('; ')}`);
        }
    } finally {
        await browser.close();
    }
    if (failures.length) {
        process.stderr.write(`${failures.length} failures; the first ones:\n${failures.slice(0, 20).join('\n')}\n`);
        process.exit(1);
    }
    process.stdout.write('preview matches kinema-cli sample within 1e-5\n');
}

main().catch((error) => {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
});
