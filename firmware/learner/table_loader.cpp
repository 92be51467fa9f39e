#include "firmware/learner/table_loader.hpp"

namespace mitpar::firmware::learner {

namespace lrn = mitpar::learner;

namespace {

std::size_t fields(const char* text, std::size_t length) {
    std::size_t n = 0;
    bool in_field = false;
    for (std::size_t i = 0; i < length; ++i) {
        const bool blank = text[i] == ' ' || text[i] == '\t' || text[i] == '\r';
        n += !blank && !in_field ? 1 : 0;
        in_field = !blank;
    }
    return n;
}

}  // namespace

void TableLoader::begin(lrn::StateTable& staging, std::uint8_t indices) {
    staging_ = &staging;
    staging_->clear();
    indices_ = indices;
    lines_ = 0;
    error_ = LoadError::kNone;
    text_status_ = lrn::TextStatus::kOk;
    error_line_ = 0;
    found_indices_ = 0;
}

void TableLoader::fail(LoadError error) {
    error_ = error;
    error_line_ = lines_;
}

void TableLoader::line(const char* text, std::size_t length) {
    ++lines_;
    if (failed()) {
        return;
    }
    const std::size_t before = staging_->size();
    const lrn::TextResult result = lrn::parse_table_text(text, length, *staging_);
    if (result.status == lrn::TextStatus::kMixedDimension) {
        // Unlike its predecessors, but a whole row: say how many indices it has.
        found_indices_ = static_cast<std::uint8_t>(fields(text, length) - lrn::kSavedMoves - 1);
        fail(LoadError::kDimension);
        return;
    }
    if (result.status != lrn::TextStatus::kOk) {
        text_status_ = result.status;
        fail(LoadError::kText);
        return;
    }
    if (staging_->size() > before) {
        const std::uint8_t found = staging_->at(before).key.count;
        if (found != indices_) {
            staging_->truncate(before);
            found_indices_ = found;
            fail(LoadError::kDimension);
        }
    }
}

void TableLoader::overlong_line() {
    ++lines_;
    if (!failed()) {
        fail(LoadError::kOverlong);
    }
}

}  // namespace mitpar::firmware::learner
