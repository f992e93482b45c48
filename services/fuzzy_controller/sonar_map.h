// SonarMap: the goal-seeking mode's memory of where it has been: an occupancy grid in the
// odometry frame, built from the sonar ring as the robot drives (Moravec and Elfes's sonar
// grid, in log-odds). A reactive controller forgets the wall it turned away from a second ago
// and is pulled back to it; the map remembers it, so a route round it can be planned
// (RoutePlanner).
//
// Each new reading is a cone (the beam width) with its nearest echo at range r, so everything in
// the cone nearer than r is free: those cells gain free evidence. The echo itself lies somewhere
// on the arc at r; only the arc's middle (echo_half_angle_rad of the axis) gains occupied
// evidence, as in Borenstein and Koren's histogram grid: marking the whole 30-degree arc paints
// doorways shut, while a mark put on the axis by an echo from the cone's edge is soon cleared by
// the free evidence of readings that see past it. Free evidence is trusted only up to
// free_range_m (thin obstacles can fall between the simulator's rays far out), echoes only up to
// echo_range_m (a wide arc far away would paint doorways shut). A reading with no echo carves free
// space up to free_range_m. Moving obstacles leave marks that free evidence later clears.
//
// An echo the map already explains is not put on the axis: when a cell the map holds for an
// obstacle lies anywhere on the echo's arc (the whole cone, within explain_band_m of the range),
// that cell most likely returned it, and it gains the evidence instead. This is what keeps
// doorways open: a cone aimed into a 0.9 m doorway from 2 m away is wider than the doorway, so it
// echoes off a door frame the map has already drawn, and marking its axis put an obstacle in the
// middle of the doorway (the benchmark's doorways_29: the door painted shut after 20 s, and the
// robot never found it again). Only an echo nothing drawn explains goes on the axis.
//
// The map sees the robot's pose from odometry, so it drifts with it; it is for the next tens of
// metres, not for a lifetime. No DDS; the controller core feeds it each scan.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "services/fuzzy_controller/goal_tracker.h"
#include "services/fuzzy_controller/new_firings.h"
#include "services/fuzzy_controller/sensor_snapshot.h"

namespace pmesh::fuzzy {

struct SonarMapConfig {
  double cell_m = 0.1;
  double half_extent_m = 30;          // the grid spans +-this about the odometry origin
  double free_range_m = 2.5;          // free space carved at most this far from a transducer
  double echo_range_m = 3.0;          // echoes farther than this are not marked
  double free_step = 0.4;             // log-odds per free observation
  double echo_step = 0.9;             // log-odds per echo on a cell of the arc's middle
  double echo_half_angle_rad = 0.09;  // the marked middle: about 5 degrees each side of the axis
  bool explain_echoes = true;         // an echo with an obstacle cell on its arc marks that cell
  double explain_band_m = 0.15;       // how near the range an arc cell explains the echo
  double clamp = 4.0;                 // log-odds kept within +-this (the map can change its mind)
  double occupied_above = 0.5;        // a cell with more log-odds than this is an obstacle
  double max_reading_age_s = 0.15;    // only readings this fresh are drawn (the pose is now's)
};

struct MapPoint {
  double x_m = 0, y_m = 0;  // odometry frame
};

// One sonar reading as the map draws it: a cone from (x, y) along heading, in the map's frame.
struct MapReading {
  double x_m = 0, y_m = 0, heading_rad = 0;
  double half_beam_rad = 0;
  double range_m = 0;
  bool echo = false;  // false: nothing within range (free space up to range_m)
};

// The cone the map draws a scan's readings as: half its beam width, or a narrow 10 degrees from a
// sender that gives none (which claims less free space than assuming the P3-AT's 30).
inline double drawn_half_beam_rad(const SonarSnapshot& sonar) {
  return sonar.beam_width_rad > 0 ? sonar.beam_width_rad / 2 : 0.087;
}

// One reading of `sonar` as the map draws it, from the robot at `pose` (the map's frame): its
// transducer turned and moved into that frame, with the drawn cone. The map and the follower's
// echo placement both see readings through this.
MapReading reading_in_map(const SonarRange& r, const SonarSnapshot& sonar,
                          const OdometrySnapshot& pose);

class SonarMap {
 public:
  explicit SonarMap(SonarMapConfig config = {});

  // Draws the scan's readings that fired since the last call, from the robot at `pose`.
  // Returns how many were drawn.
  int integrate(const SonarSnapshot& sonar, const OdometrySnapshot& pose);
  // integrate's two halves: the scan's readings that fired since the last call, as seen from
  // `pose` (each is returned once), and drawing one.
  std::vector<MapReading> new_readings(const SonarSnapshot& sonar, const OdometrySnapshot& pose);
  void draw(const MapReading& r) {
    draw_reading(r.x_m, r.y_m, r.heading_rad, r.half_beam_rad, r.range_m, r.echo);
  }

  int size() const { return size_; }  // cells per side
  double cell_m() const { return config_.cell_m; }
  // Cell indices of a point; false outside the grid.
  bool cell_of(double x_m, double y_m, int& ix, int& iy) const;
  double x_of(int ix) const { return (ix + 0.5) * config_.cell_m - config_.half_extent_m; }
  double y_of(int iy) const { return (iy + 0.5) * config_.cell_m - config_.half_extent_m; }
  float log_odds(int ix, int iy) const { return cells_[index(ix, iy)]; }
  void set_log_odds(int ix, int iy, float value) { cells_[index(ix, iy)] = value; }  // tests, tools
  bool occupied(int ix, int iy) const { return cells_[index(ix, iy)] > config_.occupied_above; }
  const SonarMapConfig& config() const { return config_; }

  // Where the map says an echo at `range_m` of a cone from (x, y) along `heading` came from: the
  // centre of the obstacle cell on its arc nearest the axis; nullopt when nothing drawn explains
  // it (then the axis is the cautious guess).
  std::optional<MapPoint> explanation(double x_m, double y_m, double heading_rad,
                                      double half_beam_rad, double range_m) const;

  // Draws one reading (tests, and integrate's work): a cone from (x, y) along `heading`.
  void draw_reading(double x_m, double y_m, double heading_rad, double half_beam_rad,
                    double range_m, bool echo);

 private:
  int index(int ix, int iy) const { return iy * size_ + ix; }
  void add(int ix, int iy, double step);
  // The obstacle cell on the echo's arc nearest its axis, if any (explain_echoes).
  bool explaining_cell(double x_m, double y_m, double heading_rad, double half_beam_rad,
                       double range_m, int& cell_x, int& cell_y) const;

  SonarMapConfig config_;
  int size_ = 0;
  std::vector<float> cells_;
  NewFirings drawn_;  // the readings already drawn
};

}  // namespace pmesh::fuzzy
