#include "motion/commands/natural_language.h"

// Natural Japanese and English → canonical commands, by rules small enough to read as tables
// (docs/natural-language.md is the grammar in prose). Three stages:
//   1. tokens: the longest lexicon entry or number at each position (the lexicon is the tables below,
//      with Japanese verb stems expanded by their conjugation class);
//   2. clauses: separators (、 , then そして …) cut the line into segments, and a Japanese verb form
//      ends a clause (Japanese puts its modifiers before the verb: 右に45度曲がって);
//   3. readings: each clause's parts (one verb, a side, a magnitude, a quantity) go to the verb's rule.
// Nothing is guessed: an unknown word, a part left over or a part a verb does not take makes the
// whole line unread (nullopt). Only a reading that asks for the impossible is an error.

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <span>

#include <fmt/format.h>

#include "motion/commands/paper_commands.h"
#include "motion/commands/text_input.h"

namespace hashire::motion {

namespace {

// ---------------------------------------------------------------------------------------------
// Tokens

// kGo is "go" / 行け: a turn with a side (go left, 右へ行け), otherwise run.
enum class Verb { kRun, kStop, kTurn, kFaster, kSlower, kJump, kGo };
// kKm is a speed only after 時速 (時速15km); kKiro (キロ) is a speed after 時速, before で (15キロで走れ) or
// with a speed change (2キロ加速), but 10キロ走って is a distance (run 10 km) and is not read.
enum class Unit { kNone, kDegree, kKmh, kKm, kKiro, kMetre, kCentimetre };
enum class Tag { kAction, kSide, kAdverb, kNumber, kUnit, kJisoku, kTarget, kFiller, kPolite, kSeparator };

// Adverbs of degree and manner. Each verb's rule says which it takes and what it makes of them
// (docs/natural-language.md, "Adverbs"): 少し is 0.5 km/h on a speed change and 45° on a turn.
enum class Adverb {
  kNone,
  kLittle,    // 少し, slightly, a bit
  kMuch,      // もっと, 大きく, much, big
  kSharp,     // 鋭く, sharp, hard: a 135° turn
  kDiagonal,  // 斜め, bear, veer: a 45° turn
  kGentle,    // 軽く, そっと, gently, lightly
  kAllOut,    // 思い切り, 全力で, as far as you can, flat out
  kSudden,    // 急に, すぐ, suddenly, now
};

constexpr double kJogKmh = 9.0;      // ジョギング, jog: a jogging pace (6:40 per km)
constexpr double kSprintKmh = 20.0;  // ダッシュ, sprint: the fastest running capture (20.1 km/h), not a sprinter's 30+

struct Token {
  Tag tag = Tag::kFiller;
  Verb verb = Verb::kRun;
  int side = 0;          // kAction (右折), kSide: +1 left, −1 right (command.h's sign), 0 none
  double degrees = 0.0;  // kAction (Uターン), kSide (後ろ): an angle the word itself fixes, 0 = none
  double value = 0.0;    // kNumber: the number
  Unit unit = Unit::kNone;
  Adverb adverb = Adverb::kNone;   // kAdverb; on a kAction, the manner its word carries (jog, bear)
  bool light = false;              // "take a", "hang a": a turn verb that a turn noun (a right, u-turn) completes
  bool adverbForm = false;         // ゆっくり, slowly: a verb said as an adverb of another (ゆっくり止まって)
  bool de = false;                 // the particle で
  bool endsClause = false;         // a Japanese verb form: its clause ends here (after a polite suffix)
  bool connective = false;         // a te-form (走って) or て+から: another clause may follow without 、
  bool particle = false;           // に へ で を まで: only after a side, a number or a unit
  std::size_t begin = 0, end = 0;  // span in the input
};

Token action(Verb verb, int side = 0, double degrees = 0.0) {
  Token t;
  t.tag = Tag::kAction, t.verb = verb, t.side = side, t.degrees = degrees;
  return t;
}
Token english(Verb verb, int side = 0, double degrees = 0.0) { return action(verb, side, degrees); }
Token japanese(Verb verb, int side = 0, double degrees = 0.0) {
  Token t = action(verb, side, degrees);
  t.endsClause = true;
  return t;
}
Token withAdverb(Token t, Adverb adverb) {
  t.adverb = adverb;
  return t;
}
Token lightTurn() {
  Token t = english(Verb::kTurn);
  t.light = true;
  return t;
}
Token sideWord(int side, double degrees = 0.0) {
  Token t;
  t.tag = Tag::kSide, t.side = side, t.degrees = degrees;
  return t;
}
Token adverb(Adverb a) {
  Token t;
  t.tag = Tag::kAdverb, t.adverb = a;
  return t;
}
Token unitWord(Unit unit) {
  Token t;
  t.tag = Tag::kUnit, t.unit = unit;
  return t;
}
Token tagged(Tag tag, bool particle = false, bool connective = false) {
  Token t;
  t.tag = tag, t.particle = particle, t.connective = connective;
  return t;
}

// ---------------------------------------------------------------------------------------------
// Japanese verbs: a stem and its conjugation class. Every form is an entry, so 走って and 走る are
// read and 走らない (negation) or 走れる (potential) are not: they are simply not in the table.

struct Ending {
  std::u32string_view text;
  bool connective = false;  // the te-form, which chains clauses: 走って右に曲がって
  bool ends = true;         // false only for a bare adverb (速く走れ is one clause: faster, then run)
};

// Imperative, te-form, plain, volitional, polite imperative, polite, polite volitional.
constexpr Ending kGodanRu[] = {{U"れ"}, {U"って", true}, {U"る"}, {U"ろう"}, {U"りなさい"}, {U"ります"}, {U"りましょう"}};
constexpr Ending kGodanBu[] = {{U"べ"}, {U"んで", true}, {U"ぶ"}, {U"ぼう"}, {U"びなさい"}, {U"びます"}, {U"びましょう"}};
// (No volitional: 向こう is "over there".)
constexpr Ending kGodanKu[] = {{U"け"}, {U"いて", true}, {U"く"}, {U"きなさい"}, {U"きます"}, {U"きましょう"}};
// 行く, whose te-form is 行って, not 行いて.
constexpr Ending kIku[] = {{U"け"}, {U"って", true}, {U"く"}, {U"こう"}, {U"きなさい"}, {U"きます"}, {U"きましょう"}};
constexpr Ending kGodanSu[] = {{U"せ"}, {U"して", true}, {U"す"}, {U"そう"}, {U"しなさい"}, {U"します"}, {U"しましょう"}};
constexpr Ending kIchidan[] = {{U"ろ"}, {U"て", true}, {U"る"}, {U"よう"}, {U"なさい"}, {U"ます"}, {U"ましょう"}};
// する-verbs (加速, ジャンプ): the bare noun is a command too, as in the paper (加速, 右折).
constexpr Ending kSuru[] = {{U""}, {U"して", true}, {U"しろ"}, {U"せよ"}, {U"する"}, {U"しよう"}, {U"しなさい"}, {U"します"}, {U"しましょう"}};
// Adverbs (速く, ゆっくり): bare they modify a verb in the same clause; with する/なる they are the verb.
constexpr Ending kAdverb[] = {{U"", false, false}, {U"して", true}, {U"しろ"}, {U"する"}, {U"しなさい"}, {U"なって", true}, {U"なれ"}};

struct Stem {
  std::u32string_view text;
  std::span<const Ending> endings;
  Token token;
};

const std::vector<Stem>& japaneseVerbs() {
  using V = Verb;
  static const std::vector<Stem> stems = {
      {U"走", kGodanRu, japanese(V::kRun)},
      {U"はし", kGodanRu, japanese(V::kRun)},
      {U"走り出", kGodanSu, japanese(V::kRun)},
      {U"走り始め", kIchidan, japanese(V::kRun)},
      {U"スタート", kSuru, japanese(V::kRun)},
      {U"ジョギング", kSuru, withAdverb(japanese(V::kRun), Adverb::kGentle)},
      {U"ジョグ", kSuru, withAdverb(japanese(V::kRun), Adverb::kGentle)},
      {U"ダッシュ", kSuru, withAdverb(japanese(V::kRun), Adverb::kAllOut)},
      {U"全力疾走", kSuru, withAdverb(japanese(V::kRun), Adverb::kAllOut)},
      {U"疾走", kSuru, withAdverb(japanese(V::kRun), Adverb::kAllOut)},
      {U"行", kIku, japanese(V::kGo)},
      {U"止ま", kGodanRu, japanese(V::kStop)},
      {U"とま", kGodanRu, japanese(V::kStop)},
      {U"立ち止ま", kGodanRu, japanese(V::kStop)},
      {U"止め", kIchidan, japanese(V::kStop)},
      {U"停止", kSuru, japanese(V::kStop)},
      {U"ストップ", kSuru, japanese(V::kStop)},
      {U"急停止", kSuru, withAdverb(japanese(V::kStop), Adverb::kSudden)},
      {U"急ブレーキ", kSuru, withAdverb(japanese(V::kStop), Adverb::kSudden)},
      {U"曲が", kGodanRu, japanese(V::kTurn)},
      {U"まが", kGodanRu, japanese(V::kTurn)},
      {U"回", kGodanRu, japanese(V::kTurn)},
      {U"まわ", kGodanRu, japanese(V::kTurn)},
      {U"折れ", kIchidan, japanese(V::kTurn)},
      {U"向", kGodanKu, japanese(V::kTurn)},
      {U"ターン", kSuru, japanese(V::kTurn)},
      {U"右折", kSuru, japanese(V::kTurn, -1)},
      {U"左折", kSuru, japanese(V::kTurn, +1)},
      {U"uターン", kSuru, japanese(V::kTurn, 0, 180)},
      {U"半回転", kSuru, japanese(V::kTurn, 0, 180)},
      {U"振り向", kGodanKu, japanese(V::kTurn, 0, 180)},
      {U"振り返", kGodanRu, japanese(V::kTurn, 0, 180)},
      {U"加速", kSuru, japanese(V::kFaster)},
      {U"スピードアップ", kSuru, japanese(V::kFaster)},
      {U"スピードを上げ", kIchidan, japanese(V::kFaster)},
      {U"速度を上げ", kIchidan, japanese(V::kFaster)},
      {U"ペースを上げ", kIchidan, japanese(V::kFaster)},
      {U"速く", kAdverb, japanese(V::kFaster)},
      {U"はやく", kAdverb, japanese(V::kFaster)},
      {U"減速", kSuru, japanese(V::kSlower)},
      {U"スピードダウン", kSuru, japanese(V::kSlower)},
      {U"スピードを落と", kGodanSu, japanese(V::kSlower)},
      {U"速度を落と", kGodanSu, japanese(V::kSlower)},
      {U"ペースを落と", kGodanSu, japanese(V::kSlower)},
      {U"スピードを下げ", kIchidan, japanese(V::kSlower)},
      {U"速度を下げ", kIchidan, japanese(V::kSlower)},
      {U"遅く", kAdverb, japanese(V::kSlower)},
      {U"おそく", kAdverb, japanese(V::kSlower)},
      {U"ゆっくり", kAdverb, japanese(V::kSlower)},
      {U"ゆっくりと", kAdverb, japanese(V::kSlower)},
      {U"跳", kGodanBu, japanese(V::kJump)},
      {U"飛", kGodanBu, japanese(V::kJump)},
      {U"と", kGodanBu, japanese(V::kJump)},
      {U"跳ね", kIchidan, japanese(V::kJump)},
      {U"ジャンプ", kSuru, japanese(V::kJump)},
      {U"跳躍", kSuru, japanese(V::kJump)},
  };
  return stems;
}

// ---------------------------------------------------------------------------------------------
// Every other word, as written after NFKC and ASCII lower-casing.

struct Phrase {
  std::u32string_view text;
  Token token;
};

const std::vector<Phrase>& phrases() {
  using V = Verb;
  static const std::vector<Phrase> table = {
      // Japanese fixed commands (drill words): 回れ右 is an about-turn to the right.
      {U"回れ右", japanese(V::kTurn, -1, 180)},
      {U"右向け右", japanese(V::kTurn, -1)},
      {U"回れ左", japanese(V::kTurn, +1, 180)},
      {U"左向け左", japanese(V::kTurn, +1)},
      // English verbs; their modifiers may stand on either side (turn right, slightly faster).
      {U"run", english(V::kRun)},
      {U"go", english(V::kGo)},
      {U"head", english(V::kTurn)},
      {U"jog", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"start jogging", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"go jogging", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"keep jogging", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"sprint", withAdverb(english(V::kRun), Adverb::kAllOut)},
      {U"dash", withAdverb(english(V::kRun), Adverb::kAllOut)},
      {U"start", english(V::kRun)},
      {U"start running", english(V::kRun)},
      {U"begin running", english(V::kRun)},
      {U"keep running", english(V::kRun)},
      {U"keep going", english(V::kRun)},
      {U"carry on", english(V::kRun)},
      {U"jogging", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"go for a jog", withAdverb(english(V::kRun), Adverb::kGentle)},
      {U"stop", english(V::kStop)},
      {U"halt", english(V::kStop)},
      {U"stop running", english(V::kStop)},
      {U"stand still", english(V::kStop)},
      {U"come to a stop", english(V::kStop)},
      {U"come to a halt", english(V::kStop)},
      {U"turn", english(V::kTurn)},
      // Turning idioms: "hang a right", "take a left turn", "bear left" (a slight turn).
      {U"hang a", lightTurn()},
      {U"take a", lightTurn()},
      {U"make a", lightTurn()},
      {U"do a", lightTurn()},
      {U"right turn", english(V::kTurn, -1)},
      {U"left turn", english(V::kTurn, +1)},
      {U"right-turn", english(V::kTurn, -1)},
      {U"left-turn", english(V::kTurn, +1)},
      {U"about-turn", english(V::kTurn, -1, 180)},
      {U"about-face", english(V::kTurn, -1, 180)},
      {U"take the next", lightTurn()},
      {U"bear", withAdverb(english(V::kTurn), Adverb::kDiagonal)},
      {U"veer", withAdverb(english(V::kTurn), Adverb::kDiagonal)},
      {U"turn around", english(V::kTurn, 0, 180)},
      {U"turn back", english(V::kTurn, 0, 180)},
      {U"u-turn", english(V::kTurn, 0, 180)},
      {U"u turn", english(V::kTurn, 0, 180)},
      {U"uturn", english(V::kTurn, 0, 180)},
      {U"make a u-turn", english(V::kTurn, 0, 180)},
      {U"half turn", english(V::kTurn, 0, 180)},
      {U"about turn", english(V::kTurn, -1, 180)},
      {U"about face", english(V::kTurn, -1, 180)},
      {U"speed up", english(V::kFaster)},
      {U"accelerate", english(V::kFaster)},
      {U"faster", english(V::kFaster)},
      {U"fast", english(V::kFaster)},
      {U"pick up the pace", english(V::kFaster)},
      {U"slow down", english(V::kSlower)},
      {U"decelerate", english(V::kSlower)},
      {U"slower", english(V::kSlower)},
      {U"slowly",
       [] {
         Token t = english(V::kSlower);
         t.adverbForm = true;
         return t;
       }()},
      {U"jump", english(V::kJump)},
      {U"leap", english(V::kJump)},
      // Sides. 後ろ (behind) fixes the angle, not the side.
      {U"右", sideWord(-1)},
      {U"みぎ", sideWord(-1)},
      {U"right", sideWord(-1)},
      {U"左", sideWord(+1)},
      {U"ひだり", sideWord(+1)},
      {U"left", sideWord(+1)},
      {U"後ろ", sideWord(0, 180)},
      {U"うしろ", sideWord(0, 180)},
      // Magnitudes of a speed change, in km/h: the paper's 小さく (0.5) and 大きく (3).
      {U"少し", adverb(Adverb::kLittle)},
      {U"すこし", adverb(Adverb::kLittle)},
      {U"ちょっと", adverb(Adverb::kLittle)},
      {U"少しだけ", adverb(Adverb::kLittle)},
      {U"ちょっとだけ", adverb(Adverb::kLittle)},
      {U"もう少し", adverb(Adverb::kLittle)},
      {U"もうちょっと", adverb(Adverb::kLittle)},
      {U"小さく", adverb(Adverb::kLittle)},
      {U"わずかに", adverb(Adverb::kLittle)},
      {U"やや", adverb(Adverb::kLittle)},
      {U"a little", adverb(Adverb::kLittle)},
      {U"a little bit", adverb(Adverb::kLittle)},
      {U"a bit", adverb(Adverb::kLittle)},
      {U"slightly", adverb(Adverb::kLittle)},
      {U"もっと", adverb(Adverb::kMuch)},
      {U"かなり", adverb(Adverb::kMuch)},
      {U"大きく", adverb(Adverb::kMuch)},
      {U"ずっと", adverb(Adverb::kMuch)},
      {U"さらに", adverb(Adverb::kMuch)},
      {U"更に", adverb(Adverb::kMuch)},
      {U"高く", adverb(Adverb::kMuch)},
      {U"遠く", adverb(Adverb::kMuch)},
      {U"遠くへ", adverb(Adverb::kMuch)},
      {U"far", adverb(Adverb::kMuch)},
      {U"high", adverb(Adverb::kMuch)},
      {U"even", adverb(Adverb::kMuch)},
      {U"much", adverb(Adverb::kMuch)},
      {U"a lot", adverb(Adverb::kMuch)},
      {U"lots", adverb(Adverb::kMuch)},
      {U"big", adverb(Adverb::kMuch)},
      {U"a big", adverb(Adverb::kMuch)},
      {U"long", adverb(Adverb::kMuch)},
      {U"a long", adverb(Adverb::kMuch)},
      {U"small", adverb(Adverb::kLittle)},
      {U"a small", adverb(Adverb::kLittle)},
      {U"鋭く", adverb(Adverb::kSharp)},
      {U"するどく", adverb(Adverb::kSharp)},
      {U"sharp", adverb(Adverb::kSharp)},
      {U"sharply", adverb(Adverb::kSharp)},
      {U"hard", adverb(Adverb::kSharp)},
      {U"斜め", adverb(Adverb::kDiagonal)},
      {U"ななめ", adverb(Adverb::kDiagonal)},
      {U"軽く", adverb(Adverb::kGentle)},
      {U"かるく", adverb(Adverb::kGentle)},
      {U"そっと", adverb(Adverb::kGentle)},
      {U"gently", adverb(Adverb::kGentle)},
      {U"lightly", adverb(Adverb::kGentle)},
      {U"softly", adverb(Adverb::kGentle)},
      {U"思い切り", adverb(Adverb::kAllOut)},
      {U"思いっきり", adverb(Adverb::kAllOut)},
      {U"おもいきり", adverb(Adverb::kAllOut)},
      {U"力いっぱい", adverb(Adverb::kAllOut)},
      {U"力一杯", adverb(Adverb::kAllOut)},
      {U"精一杯", adverb(Adverb::kAllOut)},
      {U"全力", adverb(Adverb::kAllOut)},
      {U"全力で", adverb(Adverb::kAllOut)},
      {U"全速力", adverb(Adverb::kAllOut)},
      {U"全速力で", adverb(Adverb::kAllOut)},
      {U"as far as you can", adverb(Adverb::kAllOut)},
      {U"as far as possible", adverb(Adverb::kAllOut)},
      {U"as hard as you can", adverb(Adverb::kAllOut)},
      {U"as fast as you can", adverb(Adverb::kAllOut)},
      {U"as fast as possible", adverb(Adverb::kAllOut)},
      {U"flat out", adverb(Adverb::kAllOut)},
      {U"all out", adverb(Adverb::kAllOut)},
      {U"full speed", adverb(Adverb::kAllOut)},
      {U"at full speed", adverb(Adverb::kAllOut)},
      {U"急に", adverb(Adverb::kSudden)},
      {U"きゅうに", adverb(Adverb::kSudden)},
      {U"すぐ", adverb(Adverb::kSudden)},
      {U"すぐに", adverb(Adverb::kSudden)},
      {U"今すぐ", adverb(Adverb::kSudden)},
      {U"直ちに", adverb(Adverb::kSudden)},
      {U"ただちに", adverb(Adverb::kSudden)},
      {U"suddenly", adverb(Adverb::kSudden)},
      {U"abruptly", adverb(Adverb::kSudden)},
      {U"quickly", adverb(Adverb::kSudden)},
      {U"immediately", adverb(Adverb::kSudden)},
      {U"now", adverb(Adverb::kSudden)},
      {U"right now", adverb(Adverb::kSudden)},
      {U"right away", adverb(Adverb::kSudden)},
      {U"at once", adverb(Adverb::kSudden)},
      // Units.
      {U"度", unitWord(Unit::kDegree)},
      {U"°", unitWord(Unit::kDegree)},
      {U"deg", unitWord(Unit::kDegree)},
      {U"degree", unitWord(Unit::kDegree)},
      {U"degrees", unitWord(Unit::kDegree)},
      {U"キロ", unitWord(Unit::kKiro)},
      {U"km/h", unitWord(Unit::kKmh)},
      {U"kmh", unitWord(Unit::kKmh)},
      {U"kph", unitWord(Unit::kKmh)},
      {U"km per hour", unitWord(Unit::kKmh)},
      {U"kilometres per hour", unitWord(Unit::kKmh)},
      {U"kilometers per hour", unitWord(Unit::kKmh)},
      {U"km", unitWord(Unit::kKm)},
      {U"キロメートル", unitWord(Unit::kKm)},
      {U"m", unitWord(Unit::kMetre)},
      {U"メートル", unitWord(Unit::kMetre)},
      {U"meter", unitWord(Unit::kMetre)},
      {U"meters", unitWord(Unit::kMetre)},
      {U"metre", unitWord(Unit::kMetre)},
      {U"metres", unitWord(Unit::kMetre)},
      {U"cm", unitWord(Unit::kCentimetre)},
      {U"センチ", unitWord(Unit::kCentimetre)},
      {U"センチメートル", unitWord(Unit::kCentimetre)},
      {U"centimetre", unitWord(Unit::kCentimetre)},
      {U"centimetres", unitWord(Unit::kCentimetre)},
      {U"centimeter", unitWord(Unit::kCentimetre)},
      {U"centimeters", unitWord(Unit::kCentimetre)},
      // An absolute speed: 時速 before the number; まで / to / at mark a target for a speed change.
      {U"時速", tagged(Tag::kJisoku)},
      {U"まで", tagged(Tag::kTarget, true)},
      {U"to", tagged(Tag::kTarget)},
      {U"at", tagged(Tag::kTarget)},
      // Particles and fillers carry no meaning here.
      {U"に", tagged(Tag::kTarget, true)},  // 時速20キロに加速 (to); ignored by other verbs (右に)
      {U"へ", tagged(Tag::kFiller, true)},
      {U"で", [] {
         Token t = tagged(Tag::kFiller, true);
         t.de = true;
         return t;
       }()},
      {U"を", tagged(Tag::kFiller, true)},
      {U"please", tagged(Tag::kFiller)},
      {U"the", tagged(Tag::kFiller)},
      {U"by", tagged(Tag::kFiller)},
      // Interjections and requests around a command: a PE teacher's はい、走って, "okay, run",
      // "could you turn right".
      {U"はい", tagged(Tag::kFiller)},
      {U"じゃあ", tagged(Tag::kFiller)},
      {U"では", tagged(Tag::kFiller)},
      {U"よし", tagged(Tag::kFiller)},
      {U"さあ", tagged(Tag::kFiller)},
      {U"okay", tagged(Tag::kFiller)},
      {U"ok", tagged(Tag::kFiller)},
      {U"all right", tagged(Tag::kFiller)},
      {U"alright", tagged(Tag::kFiller)},
      {U"now then", tagged(Tag::kFiller)},
      {U"could you", tagged(Tag::kFiller)},
      {U"would you", tagged(Tag::kFiller)},
      {U"can you", tagged(Tag::kFiller)},
      {U"will you", tagged(Tag::kFiller)},
      // Politeness after a te-form (走ってください, 走ってね); から keeps the chain going (走ってから跳べ).
      {U"ください", tagged(Tag::kPolite)},
      {U"下さい", tagged(Tag::kPolite)},
      {U"くれ", tagged(Tag::kPolite)},
      {U"ね", tagged(Tag::kPolite)},
      {U"よ", tagged(Tag::kPolite)},
      {U"から", tagged(Tag::kPolite, false, true)},
      // Separators between commands.
      {U"、", tagged(Tag::kSeparator)},
      {U"。", tagged(Tag::kSeparator)},
      {U",", tagged(Tag::kSeparator)},
      {U".", tagged(Tag::kSeparator)},
      {U"!", tagged(Tag::kSeparator)},
      {U"そして", tagged(Tag::kSeparator)},
      {U"それから", tagged(Tag::kSeparator)},
      {U"次に", tagged(Tag::kSeparator)},
      {U"その後", tagged(Tag::kSeparator)},
      {U"最後に", tagged(Tag::kSeparator)},
      // A drawn-out ending (走れー, 止まって〜) ends the command as 。 does.
      {U"ー", tagged(Tag::kSeparator)},
      {U"〜", tagged(Tag::kSeparator)},
      {U"~", tagged(Tag::kSeparator)},
      {U"then", tagged(Tag::kSeparator)},
      {U"and", tagged(Tag::kSeparator)},
      {U"after that", tagged(Tag::kSeparator)},
  };
  return table;
}

struct Entry {
  std::u32string text;
  Token token;
};

// All entries, longest first, so that the first match at a position is the longest one.
const std::vector<Entry>& lexicon() {
  static const std::vector<Entry> entries = [] {
    std::vector<Entry> out;
    for (const auto& stem : japaneseVerbs())
      for (const auto& ending : stem.endings) {
        Token t = stem.token;
        t.endsClause = ending.ends, t.connective = ending.connective, t.adverbForm = !ending.ends;
        out.push_back({std::u32string(stem.text) + std::u32string(ending.text), t});
      }
    for (const auto& p : phrases()) out.push_back({std::u32string(p.text), p.token});
    std::stable_sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.text.size() > b.text.size(); });
    return out;
  }();
  return entries;
}

bool isLetter(char32_t c) { return c >= U'a' && c <= U'z'; }

// English words match whole words only (m is not the start of much; run is not in rune).
// "right now" and "right away" are adverbs of time, unless the right is a side (turn right now):
// `sideFirst` reads the side, for a second attempt at a line the first could not read.
bool timeOfRight(const std::u32string& text) { return text == U"right now" || text == U"right away"; }

const Entry* longestEntry(std::u32string_view s, std::size_t pos, bool sideFirst) {
  for (const auto& e : lexicon()) {
    if (!s.substr(pos).starts_with(e.text) || (sideFirst && timeOfRight(e.text))) continue;
    const std::size_t end = pos + e.text.size();
    if (isLetter(e.text.front()) && pos > 0 && isLetter(s[pos - 1])) continue;
    if (isLetter(e.text.back()) && end < s.size() && isLetter(s[end])) continue;
    return &e;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Numbers: Arabic (45, 2.5) or kanji (四十五, 百八十, 二・五), optionally negative (so that a
// negative speed is read, then refused, rather than not read).

constexpr std::u32string_view kKanjiDigits = U"〇一二三四五六七八九";

int kanjiDigit(char32_t c) {
  if (c == U'零') return 0;
  const auto i = kKanjiDigits.find(c);
  return i == std::u32string_view::npos ? -1 : static_cast<int>(i);
}
int kanjiMultiplier(char32_t c) { return c == U'十' ? 10 : c == U'百' ? 100 : c == U'千' ? 1000 : 0; }
bool isArabic(char32_t c) { return c >= U'0' && c <= U'9'; }
bool isDigitChar(char32_t c) { return isArabic(c) || kanjiDigit(c) >= 0; }
bool isNumeral(char32_t c) { return isDigitChar(c) || kanjiMultiplier(c) > 0; }
bool isDecimalPoint(char32_t c) { return c == U'.' || c == U'・' || c == U'点'; }

// 千 百 十 in descending order, each optionally after one digit (二十, 百八十, 三百六十五). A run of
// kanji digits without them (四五) is not read: in Japanese 四五 usually means "four or five".
std::optional<double> kanjiInteger(std::u32string_view s) {
  if (s.size() == 1 && kanjiDigit(s[0]) >= 0) return kanjiDigit(s[0]);
  int total = 0, pending = -1, last = 10000;
  for (char32_t c : s) {
    if (const int d = kanjiDigit(c); d >= 0) {
      if (pending >= 0) return std::nullopt;
      pending = d;
    } else {
      const int m = kanjiMultiplier(c);
      if (m == 0 || m >= last || pending == 0) return std::nullopt;
      total += (pending < 0 ? 1 : pending) * m, pending = -1, last = m;
    }
  }
  if (pending == 0) return std::nullopt;
  return total + std::max(pending, 0);
}

std::optional<double> integerPart(std::u32string_view s) {
  if (std::all_of(s.begin(), s.end(), isArabic)) {
    double v = 0;
    for (char32_t c : s) v = v * 10 + static_cast<double>(c - U'0');
    return v;
  }
  if (std::none_of(s.begin(), s.end(), isArabic)) return kanjiInteger(s);
  return std::nullopt;  // 4十五: mixed scripts
}

// Digits after the point, Arabic or kanji, positional (二・二五 = 2.25).
std::optional<double> fractionPart(std::u32string_view s) {
  double v = 0, scale = 0.1;
  for (char32_t c : s) {
    const int d = isArabic(c) ? static_cast<int>(c - U'0') : kanjiDigit(c);
    if (d < 0) return std::nullopt;
    v += d * scale, scale /= 10;
  }
  return v;
}

std::optional<Token> readNumber(std::u32string_view s, std::size_t pos) {
  std::size_t i = pos;
  const bool negative = (s[i] == U'-' || s[i] == U'−') && i + 1 < s.size() && isNumeral(s[i + 1]);
  if (negative) ++i;
  if (!isNumeral(s[i])) return std::nullopt;
  std::size_t end = i;
  while (end < s.size() && isNumeral(s[end])) ++end;
  auto value = integerPart(s.substr(i, end - i));
  if (end + 1 < s.size() && isDecimalPoint(s[end]) && isDigitChar(s[end + 1])) {
    const std::size_t start = end + 1;
    end = start;
    while (end < s.size() && isDigitChar(s[end])) ++end;
    const auto fraction = fractionPart(s.substr(start, end - start));
    value = value && fraction ? std::optional<double>(*value + *fraction) : std::nullopt;
  }
  if (!value) return std::nullopt;
  // Arabic digits, point and all, are read as a script's numbers are, correctly rounded (2.2501 is
  // the double nearest 2.2501, not 2 + 0.2 + 0.05 + 0.0001).
  const std::u32string_view written = s.substr(i, end - i);
  if (std::all_of(written.begin(), written.end(), [](char32_t c) { return isArabic(c) || c == U'.'; })) {
    const std::string ascii(written.begin(), written.end());
    double exact = 0.0;
    if (const auto [ptr, error] = std::from_chars(ascii.data(), ascii.data() + ascii.size(), exact); error == std::errc()) value = exact;
  }
  Token t;
  t.tag = Tag::kNumber, t.value = negative ? -*value : *value, t.begin = pos, t.end = end;
  return t;
}

std::optional<std::vector<Token>> tokenize(std::u32string_view s, bool sideFirst) {
  std::vector<Token> out;
  for (std::size_t pos = 0; pos < s.size();) {
    if (s[pos] == U' ') {
      ++pos;
      continue;
    }
    const Entry* word = longestEntry(s, pos, sideFirst);
    const auto number = readNumber(s, pos);
    if (number && (!word || number->end > pos + word->text.size())) {
      out.push_back(*number), pos = number->end;
      continue;
    }
    if (!word) return std::nullopt;  // a word the tables do not know
    Token t = word->token;
    t.begin = pos, t.end = pos + word->text.size();
    out.push_back(t), pos = t.end;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Clauses

struct Clause {
  std::vector<Token> tokens;
  bool ownSegment = false;  // the only clause between two separators
};

// One segment (no separators inside) → clauses. A Japanese verb form ends its clause; only a
// te-form lets another clause follow directly (走って跳べ), so 走れ走れ or 止まれ右 are not read.
std::optional<std::vector<Clause>> splitSegment(std::span<const Token> segment) {
  std::vector<Clause> out(1);
  bool closed = false, connective = false, teForm = false;
  for (const Token& t : segment) {
    if (t.tag == Tag::kPolite) {
      if (!teForm) return std::nullopt;  // ください only after a te-form, once
      connective = t.connective, teForm = false;
      continue;
    }
    if (closed) {
      if (!connective) return std::nullopt;
      out.emplace_back(), closed = false;
    }
    out.back().tokens.push_back(t);
    if (t.endsClause) closed = true, connective = teForm = t.connective;
  }
  out.front().ownSegment = out.size() == 1;
  return out;
}

std::optional<std::vector<Clause>> splitClauses(const std::vector<Token>& tokens) {
  std::vector<Clause> out;
  auto start = tokens.begin();
  while (start != tokens.end()) {
    const auto stop = std::find_if(start, tokens.end(), [](const Token& t) { return t.tag == Tag::kSeparator; });
    if (stop != start) {
      auto clauses = splitSegment(std::span<const Token>(&*start, static_cast<std::size_t>(stop - start)));
      if (!clauses) return std::nullopt;
      out.insert(out.end(), clauses->begin(), clauses->end());
    }
    start = stop == tokens.end() ? stop : stop + 1;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// A clause's parts

struct Quantity {
  double value = 0.0;
  Unit unit = Unit::kNone;
  bool jisoku = false;  // written after 時速: a speed, with or without a unit
  bool de = false;      // followed by で (15キロで): a manner, so キロ is a speed
  std::size_t begin = 0, end = 0;
};

struct Parts {
  std::vector<Verb> verbs;
  int side = 0;
  double fixedDegrees = 0.0;  // Uターン, 後ろ, turn around
  Adverb adverb = Adverb::kNone;
  bool slowerAdverb = false;  // the slower verb came as ゆっくり / slowly (ゆっくり止まって is a gentle stop)
  bool verbAdverb = false;    // the adverb came with a verb (jog, bear), not on its own
  std::optional<Quantity> quantity;
  bool target = false;  // to / at / まで: a speed change to a value, not by it
};

// A side or a fixed angle may be said twice (右に右折) but not two different ways (左に右折).
bool addSide(Parts& p, int side, double degrees) {
  if (side != 0 && p.side != 0 && p.side != side) return false;
  if (degrees != 0 && p.fixedDegrees != 0 && p.fixedDegrees != degrees) return false;
  if (side != 0) p.side = side;
  if (degrees != 0) p.fixedDegrees = degrees;
  return true;
}

// [時速] number [unit], starting at tokens[i]; returns the index after it.
std::optional<std::size_t> addQuantity(Parts& p, const std::vector<Token>& tokens, std::size_t i) {
  if (p.quantity) return std::nullopt;  // one quantity per command
  Quantity q;
  q.begin = tokens[i].begin;
  if (tokens[i].tag == Tag::kJisoku) {
    q.jisoku = true;
    if (++i == tokens.size() || tokens[i].tag != Tag::kNumber) return std::nullopt;
  }
  q.value = tokens[i].value, q.end = tokens[i].end, ++i;
  if (i < tokens.size() && tokens[i].tag == Tag::kUnit) q.unit = tokens[i].unit, q.end = tokens[i].end, ++i;
  p.quantity = q;
  return i;
}

bool followsContent(const std::vector<Token>& tokens, std::size_t i) {
  if (i == 0) return false;
  const Tag before = tokens[i - 1].tag;
  return before == Tag::kSide || before == Tag::kNumber || before == Tag::kUnit;
}

std::optional<Parts> collectParts(const std::vector<Token>& tokens) {
  Parts p;
  bool lightVerb = false;
  int sideWords = 0;
  for (std::size_t i = 0; i < tokens.size();) {
    const Token& t = tokens[i];
    if (t.particle && !followsContent(tokens, i)) return std::nullopt;
    if (t.de && p.quantity && p.quantity->end == t.begin) p.quantity->de = true;
    if (t.tag == Tag::kJisoku || t.tag == Tag::kNumber) {
      const auto next = addQuantity(p, tokens, i);
      if (!next) return std::nullopt;
      i = *next;
      continue;
    }
    if (t.tag == Tag::kUnit) return std::nullopt;  // a unit without its number
    if (t.tag == Tag::kAction) {
      // "take a" + "right turn" / "u-turn" is one turn: the light verb is completed, not repeated.
      const bool completes = !p.verbs.empty() && p.verbs.back() == Verb::kTurn && t.verb == Verb::kTurn && (lightVerb || t.light);
      if (!completes) p.verbs.push_back(t.verb);
      lightVerb = t.light && !completes;
      if (t.verb == Verb::kSlower && t.adverbForm) p.slowerAdverb = true;
      if (t.adverb != Adverb::kNone) p.verbAdverb = true;
    }
    if ((t.tag == Tag::kAction || t.tag == Tag::kSide) && !addSide(p, t.side, t.degrees)) return std::nullopt;
    if (t.tag == Tag::kSide && ++sideWords > 1) return std::nullopt;  // right right: one turn or two? (右に右折 is one)
    if (t.adverb != Adverb::kNone) {
      if (p.adverb != Adverb::kNone) return std::nullopt;  // one adverb per command: 少し鋭く is not read
      p.adverb = t.adverb;
    }
    if (t.tag == Tag::kTarget) p.target = true;
    ++i;
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// Readings: one rule per verb. A rule returns nullopt for a part its verb does not take.

struct Reading {
  std::vector<Command> commands;
  std::exception_ptr error;  // understood but impossible; thrown once the whole line is read
};

struct Context {
  std::u32string_view input;
  const SourceLocation& where;
};

constexpr double kMaxSpeedKmh = 40.0, kMaxJumpM = kMaxJumpDistanceM, kMaxDegrees = 999.0;

std::string written(const Context& ctx, const Quantity& q) { return toUtf8(ctx.input.substr(q.begin, q.end - q.begin)); }

// Understood, but impossible: thrown once the whole line is read.
Reading refused(const Context& ctx, const std::string& why) {
  return {{}, std::make_exception_ptr(UserError(ctx.where, fmt::format("'{}': {}", toUtf8(ctx.input), why)))};
}

Reading outOfRange(const Context& ctx, const Quantity& q, const char* rule) {
  return refused(ctx, fmt::format("{} is out of range: {}", written(ctx, q), rule));
}

// bareNumber: the verb takes only speeds (a speed change), so a bare number or キロ is one.
bool isSpeed(const Quantity& q, bool bareNumber) {
  if (q.unit == Unit::kKiro) return q.jisoku || q.de || bareNumber;
  return q.unit == Unit::kKmh || (q.jisoku && (q.unit == Unit::kKm || q.unit == Unit::kNone)) || (bareNumber && q.unit == Unit::kNone);
}

bool hasDirection(const Parts& p) { return p.side != 0 || p.fixedDegrees != 0; }

Reading setSpeed(const Quantity& q, const Context& ctx) {
  if (q.value <= 0 || q.value > kMaxSpeedKmh) return outOfRange(ctx, q, "a speed is more than 0 and at most 40 km/h");
  return {{Command{CommandKind::kSetSpeed, 0, 0, q.value}}, {}};
}

// 走れ, run, 時速15キロで走れ (= 時速15キロ, then 走れ); jog and sprint (軽く走って, 全力で走れ) are
// running at kJogKmh and kSprintKmh.
std::optional<Reading> readRun(const Parts& p, const Context& ctx) {
  if (hasDirection(p)) return std::nullopt;
  if (p.adverb == Adverb::kGentle || p.adverb == Adverb::kAllOut) {
    if (p.quantity) return std::nullopt;  // jog at 12 km/h: which one?
    return Reading{{Command{CommandKind::kSetSpeed, 0, 0, p.adverb == Adverb::kGentle ? kJogKmh : kSprintKmh}, Command{CommandKind::kRun}}, {}};
  }
  if (p.adverb != Adverb::kNone && p.adverb != Adverb::kSudden) return std::nullopt;  // 少し走れ: a little of what? (now: as every command is)
  if (!p.quantity) return Reading{{Command{CommandKind::kRun}}, {}};
  if (!isSpeed(*p.quantity, false)) return std::nullopt;  // run 15: fifteen what?
  Reading r = setSpeed(*p.quantity, ctx);
  r.commands.push_back(Command{CommandKind::kRun});
  return r;
}

// そっと止まって / stop gently brakes gently; 急に止まれ / stop now is the usual stop.
std::optional<Reading> readStop(const Parts& p, const Context&) {
  if (hasDirection(p) || p.quantity) return std::nullopt;
  Command c{CommandKind::kStop};
  if (p.adverb == Adverb::kGentle)
    c.manner = Manner::kGentle;
  else if (p.adverb == Adverb::kSudden || p.adverb == Adverb::kSharp)  // 急に止まれ, stop hard
    c.manner = Manner::kForceful;
  else if (p.adverb != Adverb::kNone)
    return std::nullopt;
  return Reading{{c}, {}};
}

// A side is required, except for a half turn, which ends facing back either way: hashire then
// turns right, as 回れ右 does (and as a U-turn does on Japan's left-hand roads). A slight turn
// (少し右, bear left, 斜め左) is 45°, a sharp one (鋭く右, sharp right) 135°.
std::optional<Reading> readTurn(const Parts& p, const Context& ctx) {
  double degrees = p.fixedDegrees != 0 ? p.fixedDegrees : 90.0;
  switch (p.adverb) {
    case Adverb::kNone:
    case Adverb::kSudden: break;  // now: as every command is
    case Adverb::kLittle:
    case Adverb::kGentle:
    case Adverb::kDiagonal: degrees = 45.0; break;
    case Adverb::kSharp: degrees = 135.0; break;
    default: return std::nullopt;  // 大きく曲がる is a wide turn, not a larger angle: not read
  }
  if (p.adverb != Adverb::kNone && p.adverb != Adverb::kSudden && (p.quantity || p.fixedDegrees != 0)) return std::nullopt;
  if (p.quantity && p.fixedDegrees != 0) return std::nullopt;
  if (p.quantity) {
    if (p.quantity->jisoku || (p.quantity->unit != Unit::kNone && p.quantity->unit != Unit::kDegree)) return std::nullopt;
    degrees = p.quantity->value;
  }
  if (p.side == 0 && degrees != 180.0) return std::nullopt;
  if (p.quantity && degrees != std::floor(degrees))
    return refused(ctx, fmt::format("{} is not a whole number of degrees (an angle is 0 to 999 degrees)", written(ctx, *p.quantity)));
  if (p.quantity && (degrees < 0 || degrees > kMaxDegrees))
    return outOfRange(ctx, *p.quantity,
                      degrees < 0 ? "an angle is 0 to 999 degrees (for the other way, turn to the other side)" : "an angle is 0 to 999 degrees");
  return Reading{{Command{CommandKind::kTurn, (p.side == 0 ? -1 : p.side) * degrees}}, {}};
}

// By an adverb (少し = 0.5, plain 1, もっと = 3), by a number (2キロ加速), or to a speed
// (時速20キロまで加速, slow down to 5 km/h), which is an absolute speed.
std::optional<Reading> readSpeedChange(const Parts& p, const Context& ctx, double sign) {
  if (hasDirection(p)) return std::nullopt;
  double kmh = 1.0;
  switch (p.adverb) {
    case Adverb::kNone:
    case Adverb::kSudden: break;  // now: as every command is
    case Adverb::kLittle:
    case Adverb::kGentle: kmh = 0.5; break;
    case Adverb::kMuch: kmh = 3.0; break;
    default: return std::nullopt;
  }
  if (!p.quantity) return Reading{{Command{CommandKind::kSpeed, 0, sign * kmh}}, {}};
  const Quantity& q = *p.quantity;
  if (p.adverb != Adverb::kNone || !isSpeed(q, true)) return std::nullopt;
  if (p.target) return setSpeed(q, ctx);  // 時速20キロまで加速, slow down to 5 km/h; 時速3キロ減速 is by 3
  if (q.value <= 0 || q.value > kMaxSpeedKmh) return outOfRange(ctx, q, "a speed change is more than 0 and at most 40 km/h");
  return Reading{{Command{CommandKind::kSpeed, 0, sign * q.value}}, {}};
}
std::optional<Reading> readFaster(const Parts& p, const Context& ctx) { return readSpeedChange(p, ctx, +1.0); }
std::optional<Reading> readSlower(const Parts& p, const Context& ctx) { return readSpeedChange(p, ctx, -1.0); }

// A distance in metres or centimetres (150センチ跳べ, jump 150 cm); 軽く跳べ / a small jump is the
// shortest the model allows at that moment, 思い切り跳べ / jump as far as you can the longest.
std::optional<Reading> readJump(const Parts& p, const Context& ctx) {
  if (hasDirection(p)) return std::nullopt;
  Command c{CommandKind::kJump};
  switch (p.adverb) {
    case Adverb::kNone:
    case Adverb::kSudden: break;  // now: as every command is
    case Adverb::kLittle:
    case Adverb::kGentle: c.manner = Manner::kGentle; break;
    case Adverb::kMuch:
    case Adverb::kAllOut: c.manner = Manner::kForceful; break;
    default: return std::nullopt;
  }
  if (p.quantity) {
    const Quantity& q = *p.quantity;
    if (c.manner != Manner::kPlain || q.jisoku) return std::nullopt;
    if (q.unit != Unit::kNone && q.unit != Unit::kMetre && q.unit != Unit::kCentimetre) return std::nullopt;
    const double metres = q.unit == Unit::kCentimetre ? q.value / 100.0 : q.value;
    if (metres > kMaxJumpM && q.unit == Unit::kNone && q.value / 100.0 <= kMaxJumpM)  // jump 150: centimetres, surely
      return refused(ctx, fmt::format("{} m is out of range: a jump is more than 0 and at most 10 m (for centimetres, write {} cm)", written(ctx, q),
                                      written(ctx, q)));
    if (metres <= 0 || metres > kMaxJumpM) return outOfRange(ctx, q, "a jump is more than 0 and at most 10 m");
    c.distanceM = metres;
  }
  return Reading{{c}, {}};
}

using Rule = std::optional<Reading> (*)(const Parts&, const Context&);
constexpr std::array<Rule, 6> kRules = {readRun, readStop, readTurn, readFaster, readSlower, readJump};  // by Verb, up to kJump

Rule ruleFor(Verb v) { return kRules[static_cast<std::size_t>(v)]; }
bool isSpeedVerb(Verb v) { return v == Verb::kFaster || v == Verb::kSlower; }

std::optional<Reading> readParts(Parts p, bool ownSegment, const Context& ctx) {
  // Go: with a side it turns (go left, 右へ行け), without one it runs (go, 行け).
  for (Verb& v : p.verbs)
    if (v == Verb::kGo) v = hasDirection(p) ? Verb::kTurn : Verb::kRun;
  if (p.verbs.empty()) {
    if (!ownSegment) return std::nullopt;
    // A side on its own: a turn (right, 右へ, slightly left, 軽く左へ, 右に45度).
    if (hasDirection(p)) return p.adverb == Adverb::kSudden ? std::nullopt : readTurn(p, ctx);  // "right now": which?
    // 時速15キロ on its own: the canonical text of an absolute speed.
    if (p.adverb != Adverb::kNone || !p.quantity || !isSpeed(*p.quantity, false)) return std::nullopt;
    return setSpeed(*p.quantity, ctx);
  }
  if (p.verbs.size() == 1) return ruleFor(p.verbs[0])(p, ctx);
  if (p.verbs.size() != 2) return std::nullopt;
  // ゆっくり止まって / stop slowly: a gentle stop.
  const bool stopAndSlower = std::count(p.verbs.begin(), p.verbs.end(), Verb::kStop) == 1 &&
                             std::count(p.verbs.begin(), p.verbs.end(), Verb::kSlower) == 1 && p.slowerAdverb;
  // ゆっくり走って / run slowly: a jog, whatever the speed was (a slow-down from standing would do nothing).
  const bool slowRun = std::count(p.verbs.begin(), p.verbs.end(), Verb::kRun) == 1 &&
                       std::count(p.verbs.begin(), p.verbs.end(), Verb::kSlower) == 1 && p.slowerAdverb && p.adverb == Adverb::kNone && !p.quantity &&
                       !p.target && !hasDirection(p);
  if (slowRun) return Reading{{Command{CommandKind::kSetSpeed, 0, 0, kJogKmh}, Command{CommandKind::kRun}}, {}};
  if (stopAndSlower) {
    if (p.adverb != Adverb::kNone || p.quantity || hasDirection(p)) return std::nullopt;
    Command c{CommandKind::kStop};
    c.manner = Manner::kGentle;
    return Reading{{c}, {}};
  }
  // 速く走れ / run faster: the speed change, then run (as 時速15キロで走れ is a speed, then run). Not
  // with an absolute speed: 時速15キロでゆっくり走れ would lose the ゆっくり.
  const auto speed = std::find_if(p.verbs.begin(), p.verbs.end(), isSpeedVerb);
  const bool runAndSpeed = speed != p.verbs.end() && std::count(p.verbs.begin(), p.verbs.end(), Verb::kRun) == 1;
  const bool absolute = p.target || (p.quantity && p.quantity->jisoku);
  if (!runAndSpeed || absolute || p.verbAdverb) return std::nullopt;  // jog faster: not read
  auto r = ruleFor(*speed)(p, ctx);
  if (r) r->commands.push_back(Command{CommandKind::kRun});
  return r;
}

bool onlyFillers(const Clause& c) {
  return std::all_of(c.tokens.begin(), c.tokens.end(), [](const Token& t) { return t.tag == Tag::kFiller && !t.particle; });
}

// A clause written in the paper's notation (…、045右折) is the paper's, with its strictness.
std::optional<Reading> readClause(const Clause& clause, const Context& ctx) {
  const std::u32string_view text = ctx.input.substr(clause.tokens.front().begin, clause.tokens.back().end - clause.tokens.front().begin);
  try {
    if (auto paper = parsePaperCommand(text, ctx.where)) return Reading{{*paper}, {}};
  } catch (const UserError&) {
    return Reading{{}, std::current_exception()};
  }
  const auto parts = collectParts(clause.tokens);
  return parts ? readParts(*parts, clause.ownSegment, ctx) : std::nullopt;
}

std::u32string lowerAscii(std::u32string_view s) {
  std::u32string out(s);
  for (char32_t& c : out)
    if (c >= U'A' && c <= U'Z') c = c - U'A' + U'a';
  return out;
}

std::optional<std::vector<Command>> readLine(std::u32string_view input, const SourceLocation& where, bool sideFirst) {
  const std::u32string lower = lowerAscii(input);
  const auto tokens = tokenize(lower, sideFirst);
  if (!tokens) return std::nullopt;
  const auto clauses = splitClauses(*tokens);
  if (!clauses) return std::nullopt;
  const Context ctx{input, where};
  std::vector<Reading> readings;
  for (const auto& clause : *clauses) {
    if (onlyFillers(clause)) continue;  // "please, run"
    auto reading = readClause(clause, ctx);
    if (!reading) return std::nullopt;  // one part not understood: the line is not understood
    readings.push_back(std::move(*reading));
  }
  if (readings.empty()) return std::nullopt;
  std::vector<Command> commands;
  for (const auto& r : readings) {
    if (r.error) std::rethrow_exception(r.error);
    commands.insert(commands.end(), r.commands.begin(), r.commands.end());
  }
  return commands;
}

}  // namespace

std::optional<std::vector<Command>> parseNaturalLanguage(std::u32string_view input, const SourceLocation& where) {
  if (auto commands = readLine(input, where, false)) return commands;
  return readLine(input, where, true);  // turn right now: the right was a side
}

const std::vector<std::u32string>& naturalLanguageExamples() {
  static const std::vector<std::u32string> examples = {
      U"走って",
      U"止まって",
      U"ストップ",
      U"右に曲がって",
      U"左に曲がって",
      U"右に45度曲がって",
      U"45度左に曲がれ",
      U"後ろを向け",
      U"Uターン",
      U"少し速く",
      U"もっと速く",
      U"少し遅く",
      U"ゆっくり",
      U"2キロ加速",
      U"時速15キロで走れ",
      U"ジャンプ",
      U"2メートル跳べ",
      U"走って、右に曲がって、跳べ",
      U"右に曲がってください",
      U"run",
      U"stop",
      U"turn right",
      U"turn left",
      U"turn right 45 degrees",
      U"turn around",
      U"speed up",
      U"speed up a little",
      U"much faster",
      U"slow down",
      U"a bit slower",
      U"speed up by 2 km/h",
      U"run at 15 km/h",
      U"jump",
      U"jump 2 m",
      U"run, then turn left and jump",
      U"slightly right",
      U"軽く左へ",
      U"hang a right",
      U"bear left",
      U"jump 150 cm",
      U"150センチ跳べ",
      U"そっと止まって",
      U"思い切り跳べ",
      U"jog",
      U"sprint",
      U"ジョギング",
      U"ダッシュ",
  };
  return examples;
}

}  // namespace hashire::motion
