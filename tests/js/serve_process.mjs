// A `pace serve` process for the browser tests: started with its frames under `temp` (its
// TMPDIR), what it printed so far (`out`, `err`), a promise of its exit, and kill() (SIGKILL,
// for a test that ends early). The process is killed, too, when the test's process exits.
import { spawn } from 'node:child_process';

export function startServe(pace, args, temp) {
  const server = spawn(pace, ['serve', ...args], {
    env: { ...process.env, TMPDIR: temp },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const serve = { server, out: '', err: '' };
  server.stdout.on('data', (d) => { serve.out += d; });
  server.stderr.on('data', (d) => { serve.err += d; });
  serve.exited = new Promise((resolve) => server.on('exit', (code, signal) => resolve({ code, signal })));
  serve.kill = () => { if (server.exitCode === null && server.signalCode === null) server.kill('SIGKILL'); };
  process.on('exit', serve.kill);
  return serve;
}
