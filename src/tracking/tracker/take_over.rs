//! [`TakeOver`]: the one decision of re-acquisition, whether a find of the
//! search takes the particles over, by the kind of find and the state of
//! the track.

use crate::tracking::constants::{LOST_STREAK_RHO, NEAR, STREAK_BETTER};

/// What the search found: the marker matching as itself, or a streak of
/// its colours (the marker smeared by motion blur, which matches little).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum FindKind {
    /// A window matching at least `accept_above`.
    Match,
    /// A motion-blurred marker ([`super::search::Find::is_streak`]).
    Streak,
}

/// Why the frame was searched.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum TrackState {
    /// The particles still match (at least `search_below`), but the track
    /// is on trial: it was re-acquired at a level a look-alike reaches, or
    /// after a loss.
    OnTrial,
    /// No particle matches, and the tip is not (yet) reported lost.
    Slipping,
    /// No particle matches, and the tip is reported lost.
    Lost,
}

/// The evidence for one take-over: a find of `kind` matching at `rho`,
/// `away` px from the particles' mean (windows of `reach` px), against the track's own ρ
/// (`rival`: the best particle's for a match, the window's at the
/// particles' mean for a streak, which is compared with where they are,
/// not with their luckiest member).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct TakeOver {
    pub(super) kind: FindKind,
    pub(super) state: TrackState,
    pub(super) rho: f32,
    pub(super) away: f32,
    pub(super) reach: f32,
    pub(super) rival: f32,
}

impl TakeOver {
    /// Whether the find takes the particles over. A find is *clear* of the
    /// track when it lies at least [`NEAR`] windows from it (the particles
    /// have left the tip) or matches at least [`STREAK_BETTER`] times
    /// better (they only touch it); near and matching about as well, they
    /// are on the tip, and the filter follows it better than a restart.
    ///
    /// | find \ track | on trial | slipping | lost |
    /// |---|---|---|---|
    /// | match | confirmed (`confirmed_above`), better and clear | better | better |
    /// | streak | never (a streak is no confirmation) | clear | clear, or better and at least [`LOST_STREAK_RHO`] |
    ///
    /// Lost, the particles follow no tip: a streak that a few of them
    /// caught lies about as near as they are and matches only a little
    /// better, and it is taken from [`LOST_STREAK_RHO`] (what the finger's
    /// rim, out of view, does not reach).
    pub(super) fn holds(&self, confirmed_above: f32) -> bool {
        let better = self.rho > self.rival;
        let clear = self.away >= NEAR * self.reach || self.rho >= STREAK_BETTER * self.rival;
        match (self.kind, self.state) {
            (FindKind::Match, TrackState::OnTrial) => {
                better && self.rho >= confirmed_above && clear
            }
            (FindKind::Match, TrackState::Slipping | TrackState::Lost) => better,
            (FindKind::Streak, TrackState::OnTrial) => false,
            (FindKind::Streak, TrackState::Slipping) => clear,
            (FindKind::Streak, TrackState::Lost) => {
                clear || (better && self.rho >= LOST_STREAK_RHO)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::constants::CONFIRMED_ABOVE;

    fn take(kind: FindKind, state: TrackState, rho: f32, away: f32, rival: f32) -> bool {
        TakeOver {
            kind,
            state,
            rho,
            away: 10.0 * away,
            reach: 10.0,
            rival,
        }
        .holds(CONFIRMED_ABOVE)
    }

    use FindKind::{Match, Streak};
    use TrackState::{Lost, OnTrial, Slipping};

    #[test]
    fn a_streak_takes_over_far_from_the_particles_or_matching_better() {
        // Far away: whatever the match.
        assert!(take(Streak, Slipping, 0.05, 2.0, 0.3));
        // Near, matching about as well as the particles: they are on it.
        assert!(!take(Streak, Slipping, 0.3, 1.0, 0.3));
        assert!(!take(Streak, Slipping, 0.3, 1.0, 0.25));
        // Near, but their mean matches much worse: they are beside it.
        assert!(take(Streak, Slipping, 0.3, 1.0, 0.2));
        assert!(take(Streak, Slipping, 0.1, 0.0, 0.0));
    }

    #[test]
    fn while_lost_a_streak_takes_over_matching_better_than_the_particles_window() {
        // Near them, 1.1 times their window's ρ: only while lost.
        assert!(!take(Streak, Slipping, 0.44, 0.5, 0.4));
        assert!(take(Streak, Lost, 0.44, 0.5, 0.4));
        // Not below LOST_STREAK_RHO (the finger's rim), nor matching worse.
        assert!(!take(Streak, Lost, 0.29, 0.5, 0.27));
        assert!(!take(Streak, Lost, 0.3, 0.5, 0.35));
        // What takes over when slipping does while lost too.
        assert!(take(Streak, Lost, 0.05, 2.0, 0.1));
        assert!(take(Streak, Lost, 0.13, 0.5, 0.1));
    }

    #[test]
    fn on_trial_only_a_confirmed_match_far_away_or_matching_much_better_takes_over() {
        // Below the confirmed level: never.
        assert!(!take(Match, OnTrial, 0.9, 10.0, 0.1));
        // Far from the particles.
        assert!(take(Match, OnTrial, 0.95, 2.0, 0.9));
        // Near them, matching about as well: they are on the tip.
        assert!(!take(Match, OnTrial, 0.95, 0.5, 0.9));
        // Near them, and they only touch the tape.
        assert!(take(Match, OnTrial, 0.99, 0.5, 0.73));
        // Never a match no better than the particles, however far.
        assert!(!take(Match, OnTrial, 0.95, 5.0, 0.96));
        // A streak confirms nothing.
        assert!(!take(Streak, OnTrial, 0.5, 5.0, 0.0));
    }

    #[test]
    fn once_the_particles_match_nothing_a_better_match_takes_over_anywhere() {
        for state in [Slipping, Lost] {
            assert!(take(Match, state, 0.75, 0.0, 0.7));
            assert!(!take(Match, state, 0.75, 9.0, 0.75));
        }
    }
}
