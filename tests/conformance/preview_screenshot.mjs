// A screenshot of kinema-cli preview's page in Debian's chromium, for docs/screenshots
// (docs/screenshots/preview.sh); not a test.
//   node preview_screenshot.mjs --cli KINEMA_CLI --file FILE --out OUT.png [--name CLIP|GRAPH] [--time T] [--graph NAME]
import { spawn } from 'node:child_process';
import { chromium } from 'playwright-core';

const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const child = spawn(args.cli, ['preview', args.file, '--no-open', ...(args.graph ? ['--graph', args.graph] : [])], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => child.stdout.once('data', (d) => resolve(String(d).split('\n')[0])));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: ['--no-sandbox', '--disable-gpu'] });
try {
    const page = await browser.newPage({ viewport: { width: 1200, height: 700 } });
    await page.goto(url);
    await page.waitForFunction(() => window.kinema !== undefined);
    await page.evaluate(() => window.kinema.ready);
    await page.evaluate(([t, n]) => window.kinema.setTime(t, n || undefined), [Number(args.time || 0), args.name]);
    await page.waitForTimeout(500);
    await page.screenshot({ path: args.out });
} finally {
    await browser.close();
    child.kill('SIGTERM');
}
