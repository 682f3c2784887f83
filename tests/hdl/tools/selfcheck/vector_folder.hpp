// Writes a $readmemh vector folder (the stream names and constant files of docs/vectors.md): the
// input streams of the records, the pipeline's expected outputs for them, and its constants.
#pragma once

#include <string>
#include <vector>

#include "magfx/fixed/heading_pipeline.hpp"

namespace selfcheck {

namespace mf = magfx::fixed;

// Into the existing folder `dir`; throws std::runtime_error naming a file it cannot write.
void write_vector_folder(const std::string& dir, const mf::heading_pipeline& p,
                         const std::vector<mf::pipeline_input>& inputs);

}  // namespace selfcheck
