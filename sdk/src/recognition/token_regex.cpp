// Token regular expressions compiled to a Thompson NFA (parse -> syntax tree -> states) and run
// by state-set simulation: O(pattern * word) with no backtracking, whatever the pattern.
#include <doodle/token_regex.hpp>

#include <cctype>
#include <memory>

namespace doodle {
namespace {

constexpr size_t kMaxPatternLength = 256;
constexpr int kMaxRepeat = 16;
constexpr size_t kMaxStates = 4096;

struct Node {
  enum Kind { symbols, concat, alternate, repeat, empty } kind = empty;
  uint64_t lo = 0, hi = 0;                 // byte set for `symbols`
  std::vector<std::unique_ptr<Node>> children;
  int min = 0, max = -1;                   // repeat bounds, max -1 = unbounded
};

void add_symbol(Node& node, unsigned char c) {
  if (c < 64) node.lo |= uint64_t(1) << c;
  else if (c < 128) node.hi |= uint64_t(1) << (c - 64);
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Result<std::unique_ptr<Node>> parse() {
    auto node = parse_alternation();
    if (!error_.empty()) return fail();
    if (pos_ != text_.size()) {
      error_ = text_[pos_] == ')' ? "unbalanced ')'" : "unexpected character";
      return fail();
    }
    return node;
  }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  std::string error_;

  Diagnostic fail() const {
    return make_error("expression \"" + std::string(text_) + "\" at " + std::to_string(pos_), error_);
  }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek() const { return text_[pos_]; }

  std::unique_ptr<Node> parse_alternation() {
    auto first = parse_concat();
    if (at_end() || peek() != '|') return first;
    auto node = std::make_unique<Node>();
    node->kind = Node::alternate;
    node->children.push_back(std::move(first));
    while (error_.empty() && !at_end() && peek() == '|') {
      ++pos_;
      node->children.push_back(parse_concat());
    }
    return node;
  }

  std::unique_ptr<Node> parse_concat() {
    auto node = std::make_unique<Node>();
    node->kind = Node::concat;
    while (error_.empty() && !at_end() && peek() != '|' && peek() != ')') {
      auto atom = parse_atom();
      if (!error_.empty()) break;
      node->children.push_back(parse_quantifiers(std::move(atom)));
    }
    return node;
  }

  std::unique_ptr<Node> parse_atom() {
    auto node = std::make_unique<Node>();
    char c = peek();
    if (c == '(') {
      ++pos_;
      node = parse_alternation();
      if (!error_.empty()) return node;
      if (at_end() || peek() != ')') {
        error_ = "missing ')'";
        return node;
      }
      ++pos_;
      return node;
    }
    node->kind = Node::symbols;
    if (c == '.') {
      ++pos_;
      node->lo = ~uint64_t(0);
      node->hi = ~uint64_t(0);
      return node;
    }
    if (c == '[') {
      ++pos_;
      bool negate = !at_end() && peek() == '^';
      if (negate) ++pos_;
      size_t count = 0;
      while (!at_end() && peek() != ']') {
        char s = text_[pos_++];
        if (!std::isalpha(static_cast<unsigned char>(s))) {
          error_ = std::string("'") + s + "' is not a token symbol";
          return node;
        }
        add_symbol(*node, static_cast<unsigned char>(s));
        ++count;
      }
      if (at_end()) {
        error_ = "missing ']'";
        return node;
      }
      ++pos_;
      if (count == 0) {
        error_ = "empty class []";
        return node;
      }
      if (negate) {
        node->lo = ~node->lo;
        node->hi = ~node->hi;
      }
      return node;
    }
    if (std::isalpha(static_cast<unsigned char>(c))) {
      ++pos_;
      add_symbol(*node, static_cast<unsigned char>(c));
      return node;
    }
    error_ = std::string("unexpected '") + c + "'";
    return node;
  }

  std::unique_ptr<Node> parse_quantifiers(std::unique_ptr<Node> atom) {
    while (error_.empty() && !at_end()) {
      char c = peek();
      int min, max;
      if (c == '*') min = 0, max = -1, ++pos_;
      else if (c == '+') min = 1, max = -1, ++pos_;
      else if (c == '?') min = 0, max = 1, ++pos_;
      else if (c == '{') {
        if (!parse_braces(min, max)) return atom;
      } else break;
      auto node = std::make_unique<Node>();
      node->kind = Node::repeat;
      node->min = min;
      node->max = max;
      node->children.push_back(std::move(atom));
      atom = std::move(node);
    }
    return atom;
  }

  bool parse_number(int& value) {
    size_t begin = pos_;
    value = 0;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(peek())) && pos_ - begin < 3)
      value = value * 10 + (text_[pos_++] - '0');
    return pos_ > begin;
  }

  bool parse_braces(int& min, int& max) {
    ++pos_;
    if (!parse_number(min)) return (error_ = "expected a number after '{'"), false;
    max = min;
    if (!at_end() && peek() == ',') {
      ++pos_;
      max = -1;
      if (!at_end() && peek() != '}' && !parse_number(max)) return (error_ = "expected a number"), false;
    }
    if (at_end() || peek() != '}') return (error_ = "missing '}'"), false;
    ++pos_;
    if (min > kMaxRepeat || max > kMaxRepeat)
      return (error_ = "repeat count over " + std::to_string(kMaxRepeat)), false;
    if (max >= 0 && max < min) return (error_ = "repeat {n,m} with m < n"), false;
    return true;
  }
};

// Thompson construction: a fragment has a start state and dangling exits to patch.
struct Exit {
  int state;
  bool alt;
};
struct Fragment {
  int start;
  std::vector<Exit> exits;
};

class Builder {
 public:
  std::vector<TokenRegex::State>& states;
  bool overflow = false;

  int add(TokenRegex::State state) {
    if (states.size() >= kMaxStates) {
      overflow = true;
      return 0;
    }
    states.push_back(state);
    return int(states.size() - 1);
  }
  void patch(const std::vector<Exit>& exits, int target) {
    for (const Exit& e : exits) {
      if (overflow) return;
      (e.alt ? states[e.state].alt : states[e.state].next) = target;
    }
  }
  // An empty fragment: a split state whose both exits go to the same place.
  Fragment epsilon() {
    int s = add({TokenRegex::State::split, 0, 0, -1, -1});
    return {s, {{s, false}, {s, true}}};
  }

  Fragment emit(const Node& node) {
    if (overflow) return epsilon();
    switch (node.kind) {
      case Node::symbols: {
        int s = add({TokenRegex::State::symbol, node.lo, node.hi, -1, -1});
        return {s, {{s, false}}};
      }
      case Node::concat: {
        if (node.children.empty()) return epsilon();
        Fragment result = emit(*node.children[0]);
        for (size_t i = 1; i < node.children.size(); ++i) {
          Fragment next = emit(*node.children[i]);
          patch(result.exits, next.start);
          result.exits = std::move(next.exits);
        }
        return result;
      }
      case Node::alternate: {
        Fragment result = emit(*node.children[0]);
        for (size_t i = 1; i < node.children.size(); ++i) {
          Fragment other = emit(*node.children[i]);
          int s = add({TokenRegex::State::split, 0, 0, result.start, other.start});
          result.start = s;
          result.exits.insert(result.exits.end(), other.exits.begin(), other.exits.end());
        }
        return result;
      }
      case Node::repeat: return emit_repeat(*node.children[0], node.min, node.max);
      case Node::empty: return epsilon();
    }
    return epsilon();
  }

  Fragment emit_repeat(const Node& child, int min, int max) {
    Fragment result = epsilon();
    bool first = true;
    auto append = [&](Fragment next) {
      if (first) result = std::move(next), first = false;
      else {
        patch(result.exits, next.start);
        result.exits = std::move(next.exits);
      }
    };
    for (int i = 0; i < min; ++i) append(emit(child));
    if (max < 0) {  // star: split -> child -> back to split
      Fragment body = emit(child);
      int s = add({TokenRegex::State::split, 0, 0, body.start, -1});
      patch(body.exits, s);
      append(Fragment{s, {{s, true}}});
    } else {
      // Optional copies nest: (x(x(x)?)?)? so every exit leads past the remaining copies.
      std::vector<Exit> skips;
      for (int i = min; i < max; ++i) {
        Fragment body = emit(child);
        int s = add({TokenRegex::State::split, 0, 0, body.start, -1});
        skips.push_back({s, true});
        append(Fragment{s, body.exits});
      }
      result.exits.insert(result.exits.end(), skips.begin(), skips.end());
    }
    return result;
  }
};

bool accepts(const TokenRegex::State& state, unsigned char c) {
  if (c < 64) return (state.symbols_lo >> c) & 1;
  if (c < 128) return (state.symbols_hi >> (c - 64)) & 1;
  return false;
}

}  // namespace

Result<TokenRegex> TokenRegex::compile(std::string_view pattern) {
  if (pattern.size() > kMaxPatternLength)
    return make_error("expression", "longer than " + std::to_string(kMaxPatternLength) + " characters");
  if (pattern.empty()) return make_error("expression", "empty");
  Parser parser(pattern);
  auto tree = parser.parse();
  if (!tree) return tree.error();
  TokenRegex regex;
  regex.pattern_ = std::string(pattern);
  Builder builder{regex.states_};
  Fragment whole = builder.emit(**tree);
  int match = builder.add({State::match, 0, 0, -1, -1});
  builder.patch(whole.exits, match);
  if (builder.overflow)
    return make_error("expression \"" + regex.pattern_ + "\"", "too large (over " + std::to_string(kMaxStates) + " states)");
  regex.start_ = whole.start;
  return regex;
}

void TokenRegex::closure(std::vector<int>& set, std::vector<uint32_t>& mark, std::vector<int>& stack,
                         uint32_t stamp, int s) const {
  // Iterative, so deep chains of splits cannot overflow the stack.
  stack.assign(1, s);
  while (!stack.empty()) {
    int state = stack.back();
    stack.pop_back();
    if (state < 0 || mark[state] == stamp) continue;
    mark[state] = stamp;
    const State& st = states_[state];
    if (st.kind == State::split) {
      stack.push_back(st.alt);
      stack.push_back(st.next);
    } else {
      set.push_back(state);
    }
  }
}

std::vector<int> TokenRegex::run(std::string_view word) const {
  std::vector<int> current, next, stack;
  if (start_ < 0) return current;
  std::vector<uint32_t> mark(states_.size(), 0);
  uint32_t stamp = 1;
  closure(current, mark, stack, stamp, start_);
  for (char ch : word) {
    ++stamp;
    next.clear();
    for (int s : current)
      if (states_[s].kind == State::symbol && accepts(states_[s], static_cast<unsigned char>(ch)))
        closure(next, mark, stack, stamp, states_[s].next);
    current.swap(next);
    if (current.empty()) break;
  }
  return current;
}

bool TokenRegex::full_match(std::string_view word) const {
  for (int s : run(word))
    if (states_[s].kind == State::match) return true;
  return false;
}

bool TokenRegex::can_extend(std::string_view prefix) const {
  for (int s : run(prefix))
    if (states_[s].kind == State::symbol) return true;
  return false;
}

}  // namespace doodle
