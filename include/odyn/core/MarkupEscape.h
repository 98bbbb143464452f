#pragma once
// Text placed in XML or HTML (the FMU's modelDescription.xml, the report's SVG and tables):
// the five characters with a meaning in markup replaced by their entities.
#include <string>

namespace odyn {

/// text with & < > " ' as &amp; &lt; &gt; &quot; &#39; (valid in XML and HTML alike).
std::string markupEscaped(const std::string& text);

}  // namespace odyn
