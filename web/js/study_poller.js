// study_poller.js: incremental polling of one study: new trials via ?after=N, unfinished ones re-read cheaply.
import { api } from './api.js';
import { FINAL_STUDY, UNFINISHED_TRIAL } from './format.js';

const FAST_MS = 3000, SLOW_MS = 15000;
const NOT_QUEUED = 'running,complete,unstable,failed,pruned,cancelled';

export class StudyPoller {
  // onUpdate({study, trials, trialsChanged}) after each poll; onError(err) when a poll fails.
  constructor(id, { onUpdate, onError }) {
    this.id = id; this.onUpdate = onUpdate; this.onError = onError;
    this.study = null; this.trials = []; this.index = new Map();   // trial number -> index in trials
    this.maxTrial = -1; this.timer = null; this.stopped = false; this.ctrl = null;
  }

  start() { return this.poll(); }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    if (this.ctrl) this.ctrl.abort();
  }

  // Fetch everything again on the next poll (e.g. after a retry or a cancel).
  reset() { this.trials = []; this.index.clear(); this.maxTrial = -1; }

  lowestUnfinished() {
    for (const t of this.trials) if (UNFINISHED_TRIAL.has(t.status)) return t.trial;
    return null;
  }

  merge(list, { append }) {
    let changed = false;
    for (const t of list) {
      const i = this.index.get(t.trial);
      if (i === undefined) {
        if (!append) continue;
        this.index.set(t.trial, this.trials.length);
        this.trials.push(t);
        if (t.trial > this.maxTrial) this.maxTrial = t.trial;
        changed = true;
      } else {
        const old = this.trials[i];
        if (old.status !== t.status || old.wall_s !== t.wall_s || old.attempts !== t.attempts) {
          this.trials[i] = t; changed = true;
        }
      }
    }
    return changed;
  }

  async poll() {
    if (this.stopped) return;
    this.ctrl = new AbortController();
    const signal = this.ctrl.signal;
    let delay = FAST_MS;
    try {
      const prevStatus = this.study && this.study.status;
      const study = await api.study(this.id, { signal });
      if (prevStatus && FINAL_STUDY.has(prevStatus) && !FINAL_STUDY.has(study.status)) this.reset();
      const quiet = prevStatus && FINAL_STUDY.has(prevStatus) && FINAL_STUDY.has(study.status)
                    && this.lowestUnfinished() === null && study.progress.total === this.trials.length;
      let changed = false;
      if (!quiet) {
        const low = this.lowestUnfinished();       // before appending: only held trials can be stale
        const fresh = await api.trials(this.id, { after: this.maxTrial }, { signal });
        changed = this.merge(fresh.trials, { append: true });
        if (low !== null) {
          const upd = await api.trials(this.id, { after: low - 1, status: NOT_QUEUED }, { signal });
          changed = this.merge(upd.trials, { append: false }) || changed;
        }
      }
      this.study = study;
      if (this.stopped) return;
      await this.onUpdate({ study, trials: this.trials, trialsChanged: changed || !prevStatus });
      if (FINAL_STUDY.has(study.status) && this.lowestUnfinished() === null) delay = SLOW_MS;
    } catch (e) {
      if (this.stopped || (e && e.name === 'AbortError')) return;
      delay = SLOW_MS;
      this.onError(e);
    }
    if (!this.stopped) this.timer = setTimeout(() => this.poll(), delay);
  }
}
