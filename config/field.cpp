#include "config/field.hpp"

namespace armsight::config {

void ValidateField(const FieldSpec& spec, double value, size_t text_count,
                   const std::string& prefix) {
  const Check check(prefix);
  switch (spec.kind) {
    case FieldKind::kNumber:
      check.InRange(spec.key, value, spec.range, spec.scale);
      return;
    case FieldKind::kInteger:
      check.Require(spec.range.ForInt().Contains(value), spec.key, spec.range.DescribeInt(), value);
      return;
    case FieldKind::kTextList:
      if (text_count < spec.min_count) {
        check.Fail(spec.key,
                   "at least " + std::to_string(spec.min_count) +
                       (spec.min_count == 1 ? " name" : " names"),
                   std::to_string(text_count));
      }
      return;
    case FieldKind::kBool:
    case FieldKind::kChoice:
    case FieldKind::kText:
      return;
  }
}

}  // namespace armsight::config
