// Shared by the browser tests and the screenshot script: start
// `fwdkin view --port 0 --no-open`, launch headless Chromium.
import { spawn } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
/** The repository root. */
export const repoRoot = path.resolve(here, '../../../..');
/** The fwdkin binary under test (`FWDKIN`, else target/debug/fwdkin). */
export const fwdkinBinary = process.env.FWDKIN || path.join(repoRoot, 'target/debug/fwdkin');
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

/** Starts `fwdkin view MODEL --port 0 --no-open ARGS`; resolves with its URL once printed. */
export function startViewer(model, args = []) {
  const child = spawn(fwdkinBinary, ['view', model, '--port', '0', '--no-open', ...args], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let stdout = '';
  let stderr = '';
  child.stderr.on('data', (d) => (stderr += d));
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`fwdkin view printed no URL: ${stderr}`)), 10000);
    child.on('exit', (code) => reject(new Error(`fwdkin view exited (${code}): ${stderr}`)));
    child.stdout.on('data', (d) => {
      stdout += d;
      const line = stdout.split('\n');
      if (line.length > 1) {
        clearTimeout(timer);
        resolve({
          url: line[0].trim(),
          stderr: () => stderr,
          stop: () => child.kill('SIGINT'),
        });
      }
    });
  });
}

/** Launches headless Chromium (extra flags appended). Playwright gives it a
 * fresh temporary profile (its own --user-data-dir) and removes it on close. */
export function launchBrowser(chromium, extra = []) {
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
      ...extra,
    ],
  });
}
