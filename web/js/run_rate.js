// The time left of a design job from its recent pace, estimated as the command line does
// (studio/cli/run_rate.hpp): runs done over time taken, both summed with weights that fade over
// about a minute, so that a pause or a slower stretch fades out of the estimate within minutes
// and an early burst of runs does not set the pace.
export const MEMORY_SECONDS = 60;

export class RunRate {
  constructor() {
    this.last = null;  // [seconds, runs done] of the latest observation that counted
    this.runs = 0;
    this.seconds = 0;
  }

  // `done` runs finished at `seconds` (any clock in seconds). The first observation is only a
  // starting point: a panel may join a job long after it began; so is one with fewer runs
  // (a job started again).
  observe(done, seconds) {
    if (!this.last || done < this.last[1]) {
      this.last = [seconds, done];
      return;
    }
    const [then, before] = this.last;
    if (done === before || seconds <= then) return;
    const fade = Math.exp(-(seconds - then) / MEMORY_SECONDS);
    this.runs = this.runs * fade + (done - before);
    this.seconds = this.seconds * fade + (seconds - then);
    this.last = [seconds, done];
  }

  // Seconds until `remaining` more runs are done, or null before the pace is known.
  secondsLeft(remaining) {
    if (this.runs <= 0) return null;
    return remaining > 0 ? (remaining * this.seconds) / this.runs : 0;
  }
}

// "45 s", "3 min", "2 h 05 min".
export function durationText(seconds) {
  const s = Math.max(1, Math.round(seconds));
  if (s < 90) return `${s} s`;
  const minutes = Math.round(s / 60);
  if (minutes < 90) return `${minutes} min`;
  return `${Math.floor(minutes / 60)} h ${String(minutes % 60).padStart(2, '0')} min`;
}
