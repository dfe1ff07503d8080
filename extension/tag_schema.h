#pragma once
/// The vocabulary vecsym writes into SVG documents (namespace urn:vecsym:1, preferred prefix
/// `vecsym`). Writers (detect, and later edit/brush) and readers (clear, edit, brush) use these
/// names, so each is spelled once. Values are plain text:
///   lists are space separated ("e1 e2"), points are "x y", pair lists are "e1 e2;e3 e4",
///   frames are "angle scale mirrored" (mirrored 0/1), sources are "nodeid:0,2 otherid".
///
/// Where things live:
/// - Element group `<g vecsym:role="element">`: element, class, arrangement (if any).
/// - Artwork node tagged in place (grouping would change paint order): element, class and
///   arrangement as space-separated lists (a node can hold several elements).
/// - Arrangement group `<g vecsym:role="arrangement">`: arrangement, kind, path.
/// - Overlay layer `<g vecsym:role="overlay">` (locked, last child of the root): scene-size and one
///   item per finding, each with `shows` = the id of what it shows. The overlay items hold the full
///   record that Edit/Brush need without detecting again:
///     arrangement path: arrangement, kind, path, elements, positions, closed, spacing-rule,
///       spacing, scale-step, mirrored, pairs, unwarped, merged-from, confidence; then one text
///       per element (its number along the path) and a caption, each with shows = the arrangement;
///     element mark: element, class, arrangement, position, centroid, frame, transform, sources,
///       length, bbox;
///     symmetry item: symmetry, type, axis-point, axis-direction, center, angle, order, factor,
///       vector, score.
/// - Root: declared (prefixes of namespaces vecsym declared, removed again by clear).
/// - Any node vecsym gave an id to: added-id="1" (clear removes the id again), or added-id="empty"
///   when the node had id="" (clear sets it back to "").
namespace vecsym::tag {

constexpr const char* kPreferredPrefix = "vecsym";

// Roles of the groups vecsym creates.
constexpr const char* kRole = "role";
constexpr const char* kRoleElement = "element";
constexpr const char* kRoleArrangement = "arrangement";
constexpr const char* kRoleOverlay = "overlay";

// Identity.
constexpr const char* kElement = "element";
constexpr const char* kClass = "class";
constexpr const char* kArrangement = "arrangement";
constexpr const char* kSymmetry = "symmetry";
constexpr const char* kShows = "shows";

// Arrangement record.
constexpr const char* kKind = "kind";
constexpr const char* kPath = "path";
constexpr const char* kElements = "elements";
constexpr const char* kPositions = "positions";
constexpr const char* kClosed = "closed";
constexpr const char* kSpacingRule = "spacing-rule";
constexpr const char* kSpacing = "spacing";
constexpr const char* kScaleStep = "scale-step";
constexpr const char* kMirrored = "mirrored";
constexpr const char* kPairs = "pairs";
constexpr const char* kUnwarped = "unwarped";
constexpr const char* kMergedFrom = "merged-from";
constexpr const char* kConfidence = "confidence";

// Element record.
constexpr const char* kPosition = "position";
constexpr const char* kCentroid = "centroid";
constexpr const char* kFrame = "frame";
constexpr const char* kTransform = "transform";
constexpr const char* kSources = "sources";
constexpr const char* kLength = "length";
constexpr const char* kBbox = "bbox";

// Symmetry record.
constexpr const char* kType = "type";
constexpr const char* kAxisPoint = "axis-point";
constexpr const char* kAxisDirection = "axis-direction";
constexpr const char* kCenter = "center";
constexpr const char* kAngle = "angle";
constexpr const char* kOrder = "order";
constexpr const char* kFactor = "factor";
constexpr const char* kVector = "vector";
constexpr const char* kScore = "score";

// Bookkeeping.
constexpr const char* kSceneSize = "scene-size";
constexpr const char* kDeclared = "declared";
constexpr const char* kAddedId = "added-id";

constexpr const char* kOverlayLabel = "vecsym detections";

}  // namespace vecsym::tag
