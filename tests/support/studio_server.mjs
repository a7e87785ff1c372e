// A real `studio serve` for the Node tests (tests/web, tests/api): port 0, a store of its own in
// a temporary directory, the port read back from the line it prints on start.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const studioBinary = process.env.STUDIO ?? new URL('../../build/studio/studio', import.meta.url).pathname;
export const sourceDir = new URL('../../', import.meta.url).pathname;

// Resolves with { base: 'http://127.0.0.1:PORT', stop() } once the server listens.
export async function startStudio(extra = [], jobThreads = 2) {
  const data = mkdtempSync(join(tmpdir(), 'sms-node-'));
  const child = spawn(studioBinary, ['serve', '--port', '0', '--data', data, '--job-threads', String(jobThreads), ...extra], { stdio: ['ignore', 'pipe', 'inherit'] });
  // A test process that dies before its after() hooks (a closed pipe, a kill) takes the server with it.
  const orphaned = () => child.kill('SIGTERM');
  process.once('exit', orphaned);
  const port = await new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`studio serve did not start: ${text}`)), 30000);
    child.stdout.on('data', (chunk) => {
      text += chunk;
      const m = /http:\/\/127\.0\.0\.1:(\d+)/.exec(text);
      if (m) {
        clearTimeout(timer);
        resolve(Number(m[1]));
      }
    });
    child.on('exit', (code) => reject(new Error(`studio serve exited with ${code}: ${text}`)));
  });
  return {
    base: `http://127.0.0.1:${port}`,
    async stop() {
      process.removeListener('exit', orphaned);
      child.kill('SIGTERM');
      await new Promise((resolve) => child.once('exit', resolve));
      rmSync(data, { recursive: true, force: true });
    },
  };
}
