#pragma once
// The search and run settings the planar and the surface synthesis share
// (PlanarSynthesisOptions and SurfaceSynthesisOptions extend them), and the
// one check of their ranges that both entry points and the CLI apply.
#include <cstdint>

#include "vfd/core/utilities/cancel_flag.hpp"
#include "vfd/core/utilities/progress.hpp"

namespace vfd::texsynth {

struct SynthesisOptions {
  /// Neighbourhood side K (odd, 3 to 15).
  int neighborhood = 7;
  /// Passes per level: the planar mode's correction passes (1 to 16), the
  /// surface mode's refinement passes after the sweep (0 to 16).
  int passes = 2;
  /// k-coherence (Tong et al. 2002): each coherent candidate also brings the
  /// `coherence_set` exemplar pixels whose neighbourhoods are most like its
  /// own, and the neighbourhood is looked up in a kd-tree over PCA-reduced
  /// exemplar neighbourhoods (the non-coherent fallback). 0: plain coherence
  /// (Ashikhmin 2001). 0 to 32.
  int coherence_set = 2;
  /// PCA dimensions of the kd-tree and the k-coherence sets (1 to 64).
  int pca_dimensions = 12;
  /// Random candidates per pixel or point and pass in the fast search (0 to 64).
  int random_candidates = 3;
  /// Try every exemplar coordinate (the reference, slow).
  bool exact = false;
  std::uint64_t seed = 1;
  /// Worker threads (0 = all); the result does not depend on it.
  int threads = 0;
  ProgressFn progress;
  /// Polled per output pixel (planar) or per vertex (surface) while they are
  /// searched: once set, the synthesis throws CancelledError after at most one
  /// pixel's or vertex's search per worker. Null: never.
  const CancelFlag* cancel = nullptr;
};

/// Throws InvalidInputError (the message names the option and the value)
/// when an option is out of the range its comment gives, with `min_passes`
/// the least number of passes the mode accepts, or when the exemplar's
/// `channels` are not 1 to 4.
void checkSynthesisOptions(const SynthesisOptions& options, int min_passes, int channels);

}  // namespace vfd::texsynth
