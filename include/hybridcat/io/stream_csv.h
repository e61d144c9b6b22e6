#pragma once

#include <iosfwd>
#include <string>

#include "hybridcat/core/object_stream.h"
#include "hybridcat/core/result.h"

namespace hybridcat::io {

/// Object streams as CSV (docs/file_formats.md): a header row, then one object per row.
/// Columns named `<feature>_<characteristic>` carry the values, grouped by feature in the
/// order the header first names each feature; an optional `type` column names the object
/// type; the `correct_action` column names the one action rewarded positively. Other columns
/// are refused, so that a typo is not silently ignored.
///
/// The schema is read from the header, the actions from the `correct_action` values in order
/// of first appearance unless `actions` is given. `source` names the input in messages, which
/// also give line and column.
Result<ObjectStream> readStreamCsv(std::istream& in,
                                   const std::string& source,
                                   const ActionSet* actions = nullptr);
Result<ObjectStream> readStreamCsvFile(const std::string& path, const ActionSet* actions = nullptr);

/// Writes a stream so that readStreamCsv reads back exactly the same values (shortest
/// round-trip formatting).
void writeStreamCsv(std::ostream& out, const ObjectStream& stream);

}  // namespace hybridcat::io
