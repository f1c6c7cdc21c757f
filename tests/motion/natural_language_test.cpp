// Natural Japanese and English (docs/natural-language.md): phrases and the canonical commands they
// mean, inputs that must be refused, and the exact messages for impossible requests.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/user_error.h"
#include "motion/commands/command_parser.h"
#include "motion/commands/natural_language.h"
#include "motion/commands/text_input.h"

namespace hashire::motion {
namespace {

struct Case {
  const char* input;
  const char* expected;  // canonicalText of the commands
};

// Grouped by what they exercise; every row goes through the top-level parser, as a user's input does.
const std::vector<Case> kPhrases = {
    // Run.
    {"走って", "走れ"},
    {"走る", "走れ"},
    {"走れ。", "走れ"},
    {"走れ！", "走れ"},
    {"走りなさい", "走れ"},
    {"走ります", "走れ"},
    {"走りましょう", "走れ"},
    {"走ろう", "走れ"},
    {"走り出せ", "走れ"},
    {"走り出して", "走れ"},
    {"走り始めて", "走れ"},
    {"はしれ", "走れ"},
    {"はしって", "走れ"},
    {"スタート", "走れ"},
    {"スタートして", "走れ"},
    {"走ってください", "走れ"},
    {"走って下さい", "走れ"},
    {"走ってくれ", "走れ"},
    {"走ってね", "走れ"},
    {"run", "走れ"},
    {"Run!", "走れ"},
    {"RUN", "走れ"},
    {"start running", "走れ"},
    {"Start running.", "走れ"},
    {"begin running", "走れ"},
    {"keep running", "走れ"},
    {"go", "走れ"},
    {"start", "走れ"},
    {"please run", "走れ"},
    {"run, please", "走れ"},
    {"please, run", "走れ"},
    // Stop.
    {"止まれ", "停止"},
    {"止まって", "停止"},
    {"止まってください", "停止"},
    {"止まる", "停止"},
    {"止めて", "停止"},
    {"とまれ", "停止"},
    {"立ち止まって", "停止"},
    {"ストップ", "停止"},
    {"ストップして", "停止"},
    {"停止して", "停止"},
    {"停止しろ", "停止"},
    {"停止。", "停止"},
    {"stop", "停止"},
    {"Stop!", "停止"},
    {"halt", "停止"},
    {"stop running", "停止"},
    {"stand still", "停止"},
    {"please stop", "停止"},
    // Turns: a side, optionally an angle; 90° when none is given.
    {"右に曲がれ", "右折"},
    {"右に曲がって", "右折"},
    {"左に曲がれ", "左折"},
    {"左へ曲がって", "左折"},
    {"右に曲がってください", "右折"},
    {"右に曲がってね", "右折"},
    {"左に曲がって下さい", "左折"},
    {"右へ曲がる", "右折"},
    {"みぎにまがって", "右折"},
    {"ひだりにまがれ", "左折"},
    {"右に回って", "右折"},
    {"左に折れて", "左折"},
    {"右を向け", "右折"},
    {"左を向いて", "左折"},
    {"右折して", "右折"},
    {"左折してください", "左折"},
    {"右にターン", "右折"},
    {"右向け右", "右折"},
    {"左向け左", "左折"},
    {"右へ45度曲がって", "045右折"},
    {"右に45度曲がって", "045右折"},
    {"45度右に曲がれ", "045右折"},
    {"左に30度曲がって", "030左折"},
    {"右に45°曲がれ", "045右折"},
    {"四十五度右折", "045右折"},
    {"四十五度左に曲がって", "045左折"},
    {"百八十度右に曲がって", "180右折"},
    {"右に百二十度回れ", "120右折"},
    {"三百六十度左に回って", "360左折"},
    {"二十度右折", "020右折"},
    {"十度左折して", "010左折"},
    {"九百九十九度左に回って", "999左折"},
    {"60度左折", "060左折"},
    {"turn right", "右折"},
    {"turn left", "左折"},
    {"Turn Right.", "右折"},
    {"turn to the left", "左折"},
    {"right turn", "右折"},
    {"left turn", "左折"},
    {"turn right 45 degrees", "045右折"},
    {"turn left 45 degrees", "045左折"},
    {"turn right 45°", "045右折"},
    {"turn right 45deg", "045右折"},
    {"turn left by 30 degrees", "030左折"},
    {"turn 45 degrees to the right", "045右折"},
    {"turn left 1 degree", "001左折"},
    {"turn right 90 degrees", "右折"},
    {"turn left 270 degrees", "270左折"},
    {"turn right 45", "045右折"},
    {"please turn left", "左折"},
    // Half turns: to the right unless a side is given.
    {"turn around", "180右折"},
    {"turn back", "180右折"},
    {"u-turn", "180右折"},
    {"make a U-turn", "180右折"},
    {"half turn", "180右折"},
    {"half turn left", "180左折"},
    {"turn around to the left", "180左折"},
    {"about turn", "180右折"},
    {"turn 180 degrees", "180右折"},
    {"Uターン", "180右折"},
    {"Ｕターンして", "180右折"},
    {"左にUターン", "180左折"},
    {"後ろを向け", "180右折"},
    {"後ろを向いて", "180右折"},
    {"うしろを向いてください", "180右折"},
    {"振り向いて", "180右折"},
    {"振り返れ", "180右折"},
    {"回れ右", "180右折"},
    {"半回転して", "180右折"},
    {"百八十度回って", "180右折"},
    // Faster, by the magnitude table: 少し 0.5, plain 1, もっと 3.
    {"加速して", "加速"},
    {"速く", "加速"},
    {"速くして", "加速"},
    {"速くなって", "加速"},
    {"はやく", "加速"},
    {"スピードアップ", "加速"},
    {"スピードを上げて", "加速"},
    {"ペースを上げろ", "加速"},
    {"少し速く", "小さく加速"},
    {"ちょっと加速", "小さく加速"},
    {"ちょっと速くして", "小さく加速"},
    {"少しだけ加速して", "小さく加速"},
    {"もう少し速く", "小さく加速"},
    {"小さく加速して", "小さく加速"},
    {"もっと速く", "大きく加速"},
    {"かなり加速", "大きく加速"},
    {"大きく加速してください", "大きく加速"},
    {"ずっと速く", "大きく加速"},
    {"speed up", "加速"},
    {"accelerate", "加速"},
    {"faster", "加速"},
    {"pick up the pace", "加速"},
    {"speed up a little", "小さく加速"},
    {"a little faster", "小さく加速"},
    {"slightly faster", "小さく加速"},
    {"a bit faster", "小さく加速"},
    {"accelerate a little bit", "小さく加速"},
    {"much faster", "大きく加速"},
    {"a lot faster", "大きく加速"},
    {"lots faster", "大きく加速"},
    {"speed up a lot", "大きく加速"},
    // Slower.
    {"減速して", "減速"},
    {"減速", "減速"},
    {"遅く", "減速"},
    {"遅くして", "減速"},
    {"ゆっくり", "減速"},
    {"スピードを落として", "減速"},
    {"スピードダウン", "減速"},
    {"速度を下げて", "減速"},
    {"少し遅く", "小さく減速"},
    {"ちょっとゆっくり", "小さく減速"},
    {"もっとゆっくり", "大きく減速"},
    {"かなり減速して", "大きく減速"},
    {"slow down", "減速"},
    {"decelerate", "減速"},
    {"slower", "減速"},
    {"a bit slower", "小さく減速"},
    {"slow down a little", "小さく減速"},
    {"slightly slower", "小さく減速"},
    {"much slower", "大きく減速"},
    {"slow down a lot", "大きく減速"},
    // Speed changes by a number, and to a speed.
    {"2キロ加速", "2km/h加速"},
    {"2キロ減速して", "2km/h減速"},
    {"speed up by 2 km/h", "2km/h加速"},
    {"speed up by 2", "2km/h加速"},
    {"slow down by 1.5 km/h", "1.5km/h減速"},
    {"accelerate by 3 kph", "大きく加速"},
    {"時速20キロまで加速", "時速20キロ"},
    {"20キロまで加速して", "時速20キロ"},
    {"accelerate to 20 km/h", "時速20キロ"},
    {"slow down to 5 km/h", "時速5キロ"},
    {"時速10キロに減速して", "時速10キロ"},
    // Absolute speed: set_speed, then run.
    {"時速15キロで走れ", "時速15キロ、走れ"},
    {"時速15キロで走って", "時速15キロ、走れ"},
    {"時速十五キロで走ってください", "時速15キロ、走れ"},
    {"時速15kmで走れ", "時速15キロ、走れ"},
    {"時速15で走れ", "時速15キロ、走れ"},
    {"15キロで走って", "時速15キロ、走れ"},
    {"時速12.5キロで走る", "時速12.5キロ、走れ"},
    {"run at 15 km/h", "時速15キロ、走れ"},
    {"run at 15km/h", "時速15キロ、走れ"},
    {"run 15 km/h", "時速15キロ、走れ"},
    {"run at 10 kph", "時速10キロ、走れ"},
    {"run at 12 kilometres per hour", "時速12キロ、走れ"},
    {"start running at 8 km/h", "時速8キロ、走れ"},
    {"Run at 15 KM/H", "時速15キロ、走れ"},
    {"時速15キロ", "時速15キロ"},
    {"at 15 km/h", "時速15キロ"},
    {"15 km/h", "時速15キロ"},
    // A speed adverb with run: the change, then run.
    {"速く走れ", "加速、走れ"},
    {"もっと速く走って", "大きく加速、走れ"},
    {"ゆっくり走って", "時速9キロ、走れ"},
    {"run faster", "加速、走れ"},
    {"run a little faster", "小さく加速、走れ"},
    {"run slowly", "時速9キロ、走れ"},
    // Jumps: the script's default distance, or metres.
    {"跳べ", "跳躍"},
    {"跳んで", "跳躍"},
    {"飛べ", "跳躍"},
    {"飛んでください", "跳躍"},
    {"とべ", "跳躍"},
    {"ジャンプ", "跳躍"},
    {"ジャンプして", "跳躍"},
    {"跳躍して", "跳躍"},
    {"跳ねて", "跳躍"},
    {"2メートル跳べ", "2.0跳躍"},
    {"2mジャンプ", "2.0跳躍"},
    {"1.5メートル跳んで", "1.5跳躍"},
    {"二・五メートル跳べ", "2.5跳躍"},
    {"二点五メートル跳んで", "2.5跳躍"},
    {"一メートル跳んでください", "1.0跳躍"},
    {"十メートル跳べ", "10跳躍"},
    {"jump", "跳躍"},
    {"Jump!", "跳躍"},
    {"leap", "跳躍"},
    {"jump 2 m", "2.0跳躍"},
    {"jump 2m", "2.0跳躍"},
    {"jump 2.5 meters", "2.5跳躍"},
    {"jump 1 metre", "1.0跳躍"},
    {"jump 0.8 metres", "0.8跳躍"},
    {"jump 2", "2.0跳躍"},
    // Small and sharp turns, by an adverb, or a side on its own.
    {"slightly left", "045左折"},
    {"turn slightly left", "045左折"},
    {"turn a little to the right", "045右折"},
    {"a bit left", "045左折"},
    {"sharp left", "135左折"},
    {"turn sharply right", "135右折"},
    {"hard right", "135右折"},
    {"軽く右へ", "045右折"},
    {"ちょっと左に曲がって", "045左折"},
    {"わずかに右に曲がれ", "045右折"},
    {"斜め右に曲がって", "045右折"},
    {"斜め左へ", "045左折"},
    {"鋭く左に曲がって", "135左折"},
    {"そっと右に曲がれ", "045右折"},
    {"left", "左折"},
    {"Right.", "右折"},
    {"左へ", "左折"},
    {"右に30度", "030右折"},
    {"left 60 degrees", "060左折"},
    // Turning idioms.
    {"hang a left", "左折"},
    {"Hang a right!", "右折"},
    {"take a right", "右折"},
    {"take a left turn", "左折"},
    {"make a right turn", "右折"},
    {"do a u-turn", "180右折"},
    {"make a left u-turn", "180左折"},
    {"bear right", "045右折"},
    {"veer left", "045左折"},
    {"go right", "右折"},
    {"head left", "左折"},
    {"turn to the left", "左折"},
    {"左へ行け", "左折"},
    {"右に行って", "右折"},
    {"行け", "走れ"},
    // Jumps in centimetres, and jumps by manner.
    {"jump 120 cm", "1.2跳躍"},
    {"jump 80 centimetres", "0.8跳躍"},
    {"leap 175 centimeters", "1.75跳躍"},
    {"120センチ跳んで", "1.2跳躍"},
    {"百五十センチメートル跳べ", "1.5跳躍"},
    {"思いっきり跳んで", "全力で跳躍"},
    {"力いっぱいジャンプ", "全力で跳躍"},
    {"全力でジャンプして", "全力で跳躍"},
    {"大きく跳べ", "全力で跳躍"},
    {"leap as far as possible", "全力で跳躍"},
    {"a long jump", "全力で跳躍"},
    {"jump lightly", "軽く跳躍"},
    {"かるく跳んで", "軽く跳躍"},
    {"小さく跳べ", "軽く跳躍"},
    {"a little jump", "軽く跳躍"},
    // Now: as every command is (a stop: the usual, hardest one).
    {"急に跳べ", "跳躍"},
    {"turn right now", "右折"},
    {"take a left right away", "左折"},
    {"jump immediately", "跳躍"},
    // Stops by manner.
    {"そっと止まれ", "ゆっくり停止"},
    {"ゆっくり止まってください", "ゆっくり停止"},
    {"stop softly", "ゆっくり停止"},
    {"gently stop", "ゆっくり停止"},
    {"すぐ止まれ", "急停止"},
    {"今すぐ止まって", "急停止"},
    {"stop right now", "急停止"},
    {"stop immediately", "急停止"},
    {"halt at once", "急停止"},
    {"suddenly stop", "急停止"},
    {"急停止して", "急停止"},
    // Jogging (9 km/h) and sprinting (20 km/h).
    {"jog", "時速9キロ、走れ"},
    {"start jogging", "時速9キロ、走れ"},
    {"go jogging", "時速9キロ、走れ"},
    {"run lightly", "時速9キロ、走れ"},
    {"ジョグして", "時速9キロ、走れ"},
    {"ジョギングしましょう", "時速9キロ、走れ"},
    {"かるく走れ", "時速9キロ、走れ"},
    {"sprint!", "時速20キロ、走れ"},
    {"dash", "時速20キロ、走れ"},
    {"run flat out", "時速20キロ、走れ"},
    {"run at full speed", "時速20キロ、走れ"},
    {"run all out", "時速20キロ、走れ"},
    {"ダッシュして", "時速20キロ、走れ"},
    {"全力疾走", "時速20キロ、走れ"},
    {"思い切り走って", "時速20キロ、走れ"},
    {"jog, then sprint", "時速9キロ、走れ、時速20キロ、走れ"},
    {"軽く走って、そっと止まって", "時速9キロ、走れ、ゆっくり停止"},
    // 時速 with a speed change is by how much; に / まで make it a target.
    {"時速2キロ加速", "2km/h加速"},
    {"時速3キロ減速して", "大きく減速"},
    {"時速18キロに加速", "時速18キロ"},
    {"時速12キロまで減速", "時速12キロ"},
    {"12キロで走れ", "時速12キロ、走れ"},
    // A slow run is a jog, from standing too.
    {"ゆっくりと走って", "時速9キロ、走れ"},
    {"go slowly", "時速9キロ、走れ"},
    // Interjections, drawn-out endings, requests.
    {"はい、止まって", "停止"},
    {"じゃあ右に曲がって", "右折"},
    {"よし、跳べ", "跳躍"},
    {"OK, jump", "跳躍"},
    {"alright, run", "走れ"},
    {"止まれー", "停止"},
    {"走って〜", "走れ"},
    {"跳んでよ", "跳躍"},
    {"can you stop", "停止"},
    {"would you please jump", "跳躍"},
    {"走って、それから最後に止まって", "走れ、停止"},
    // More words of the same kinds.
    {"come to a halt", "停止"},
    {"stop hard", "急停止"},
    {"急ブレーキ", "急停止"},
    {"keep going", "走れ"},
    {"run fast", "加速、走れ"},
    {"even faster", "大きく加速"},
    {"さらに加速", "大きく加速"},
    {"高く跳べ", "全力で跳躍"},
    {"jump far", "全力で跳躍"},
    {"全速力で走って", "時速20キロ、走れ"},
    {"go for a jog", "時速9キロ、走れ"},
    {"take the next left", "左折"},
    {"about-face", "180右折"},
    {"回れ左", "180左折"},
    {"やや左に曲がって", "045左折"},
    // Several commands in one line.
    {"走って、右に曲がって、跳べ", "走れ、右折、跳躍"},
    {"走って右に曲がって跳べ", "走れ、右折、跳躍"},
    {"走ってから右に曲がって", "走れ、右折"},
    {"走って。止まって。", "走れ、停止"},
    {"走れ、そして跳べ", "走れ、跳躍"},
    {"走って、それから左に曲がって", "走れ、左折"},
    {"右に曲がって、次に跳べ", "右折、跳躍"},
    {"走ってください、そして止まってください", "走れ、停止"},
    {"時速15キロで走って、45度右に曲がって、2メートル跳べ", "時速15キロ、走れ、045右折、2.0跳躍"},
    {"少し速く、もっと速く", "小さく加速、大きく加速"},
    {"走れ、走れ", "走れ、走れ"},
    {"run, then turn left and jump", "走れ、左折、跳躍"},
    {"run and jump", "走れ、跳躍"},
    {"run then stop", "走れ、停止"},
    {"turn right 45 degrees, then jump 2 m", "045右折、2.0跳躍"},
    {"speed up a little and turn around", "小さく加速、180右折"},
    {"run at 12 km/h, turn left, then slow down", "時速12キロ、走れ、左折、減速"},
    {"run. stop.", "走れ、停止"},
    {"jump 2.5 m. stop", "2.5跳躍、停止"},
    {"run after that stop", "走れ、停止"},
    {"走って, turn right", "走れ、右折"},
    {"右に曲がってから跳んで", "右折、跳躍"},
    {"走って走って", "走れ、走れ"},
    {"run at 15 km/h and jump 2 m", "時速15キロ、走れ、2.0跳躍"},
    {"turn right and then jump", "右折、跳躍"},
    {"走って、、跳べ", "走れ、跳躍"},
    // The paper's notation as one part of a line (alone, the paper's parser reads it first).
    {"走れ、045右折", "走れ、045右折"},
    {"走って045右折", "走れ、045右折"},
    {"大きく加速、跳躍", "大きく加速、跳躍"},
    {"時速15キロ、走れ", "時速15キロ、走れ"},
    {"2km/h加速", "2km/h加速"},
    {"run, 1.5跳躍", "走れ、1.5跳躍"},
    // Input as people type it: full-width, half-width katakana, spaces.
    {"ｒｕｎ　ａｔ　１５ｋｍ／ｈ", "時速15キロ、走れ"},
    {"右に４５度曲がって", "045右折"},
    {"ｼﾞｬﾝﾌﾟ", "跳躍"},
    {"  右に  曲がって  ", "右折"},
    {"時速 15 キロ で 走れ", "時速15キロ、走れ"},
    {"turn   right", "右折"},
};

std::string parsed(const std::string& input) { return canonicalText(parseCommandText(input)); }

std::string errorOf(const std::string& input) {
  try {
    parseCommandText(input, SourceLocation{"s.txt", 3, 0, {}});
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(NaturalLanguage, PhrasesMeanTheirCanonicalCommands) {
  EXPECT_GE(kPhrases.size(), 150u);
  for (const auto& [input, expected] : kPhrases) {
    try {
      EXPECT_EQ(parsed(input), expected) << input;
    } catch (const UserError& e) {
      ADD_FAILURE() << input << ": " << e.what();
    }
  }
}

// Not read (unknown words, a part missing or left over, negation) or read but impossible: all are
// UserErrors, never a guess.
struct Refusal {
  const char* input;
  const char* because;  // part of the message: "unknown command" = not read (nullopt), else read but impossible
};

const std::vector<Refusal> kRefused = {
    {"走らないで", "unknown command"},  // negation is not read
    {"止まるな", "unknown command"},    // nor the negative imperative
    {"don't stop", "unknown command"},
    {"do not run", "unknown command"},
    {"fly", "unknown command"},
    {"右に走れ", "unknown command"},  // a side with run
    {"turn", "unknown command"},      // a turn without a side
    {"曲がれ", "unknown command"},
    {"turn 45 degrees", "unknown command"},
    {"45度", "unknown command"},      // an angle without a side
    {"走れ走れ", "unknown command"},  // two imperatives need a separator (走れ、走れ is two commands)
    {"止まれ右", "unknown command"},  // nothing may follow an imperative in its clause
    {"hello world", "unknown command"},
    {"今日はいい天気", "unknown command"},
    {"走って、飛べ、歌え", "unknown command"},  // one part not understood: nothing is
    {"run, fly", "unknown command"},
    {"run jump", "unknown command"},                   // two verbs in one clause
    {"少し走れ", "unknown command"},                   // a magnitude with a verb that takes none
    {"turn slightly", "unknown command"},              // a slight turn still needs a side
    {"大きく右に曲がって", "unknown command"},         // a wide turn, not a larger angle
    {"少し鋭く右に曲がって", "unknown command"},       // two adverbs
    {"slightly right 30 degrees", "unknown command"},  // an adverb and an angle
    {"jog faster", "unknown command"},                 // jog carries its own speed
    {"jog at 12 km/h", "unknown command"},
    {"思い切り止まれ", "unknown command"},              // all-out goes with run and jump, not stop
    {"jump hard", "unknown command"},                   // hard is a sharp turn, not a long jump
    {"jump 2 m as far as you can", "unknown command"},  // a distance and all-out
    {"軽く2メートル跳べ", "unknown command"},
    {"take a jump", "unknown command"},    // "take a" goes with a turn
    {"jump 150 feet", "unknown command"},  // feet are not read (metres and centimetres are)
    {"少し止まって", "unknown command"},   // a little of a stop?
    {"head", "unknown command"},           // a direction verb needs its side
    {"jump 1500 cm", "out of range"},
    {"10キロ走って", "unknown command"},  // a distance (run 10 km), not a speed
    {"15キロ", "unknown command"},        // alone: 15 km or 15 km/h?
    {"right right", "unknown command"},   // one turn or two? (right, right is two)
    {"turn left left", "unknown command"},
    {"jump 150", "(for centimetres, write 150 cm)"},
    {"turn right -45 degrees", "for the other way, turn to the other side"},
    {"-1.0跳躍", "a jump is more than 0 and at most 10 m (got -1.0 m)"},
    {"0.0跳躍", "a jump is more than 0 and at most 10 m (got 0.0 m)"},
    {"左に右折", "unknown command"},     // two sides
    {"90度Uターン", "unknown command"},  // an angle with a word that fixes it
    {"jump 2 km/h", "unknown command"},  // the wrong unit
    {"run at 15", "unknown command"},    // fifteen what?
    {"15キロ跳べ", "unknown command"},
    {"speed up a little by 2 km/h", "unknown command"},
    {"十十度右折", "unknown command"},                // not a kanji numeral
    {"四五度右折", "unknown command"},                // 四五 is "four or five"
    {"早く走れ", "unknown command"},                  // 早く (early) is not 速く (fast)
    {"時速15キロでゆっくり走れ", "unknown command"},  // the absolute speed would hide ゆっくり
    {"速く右に曲がれ", "unknown command"},            // a speed change and a turn need two clauses
    {"右に跳べ", "unknown command"},                  // a side with a verb that takes none
    {"後ろに走れ", "unknown command"},
    {"Uターン左", "unknown command"},  // nothing may follow a bare する-noun in its clause
    {"run run", "unknown command"},
    {"stop?", "unknown command"},   // a question is not a command
    {"走れる", "unknown command"},  // the potential form (can run) is not a command
    {"走ってくださいください", "unknown command"},
    {"走ってください走って", "unknown command"},  // only a bare te-form chains
    {"ください", "unknown command"},
    {"please", "unknown command"},
    {"右に曲がって 2 m", "unknown command"},
    {"run 1000 km/h", "out of range"},  // read, but impossible
    {"時速50キロで走れ", "out of range"},
    {"時速0キロ", "out of range"},
    {"run at -5 km/h", "out of range"},
    {"turn right 1000 degrees", "out of range"},
    {"千度右に曲がれ", "out of range"},
    {"右に22.5度曲がれ", "is not a whole number of degrees"},
    {"jump 0 m", "out of range"},
    {"jump 12 m", "out of range"},
    {"speed up by 50 km/h", "out of range"},
    {"走って、1000右折", "must be three digits"},  // the paper's strictness inside a line
};

TEST(NaturalLanguage, RefusedInputsAreUserErrors) {
  EXPECT_GE(kRefused.size(), 20u);
  for (const auto& [input, because] : kRefused) EXPECT_NE(errorOf(input).find(because), std::string::npos) << input << " → " << errorOf(input);
}

TEST(NaturalLanguage, ImpossibleRequestsNameTheInputAndTheQuantity) {
  EXPECT_EQ(errorOf("run 1000 km/h"), "s.txt:3: 'run 1000 km/h': 1000 km/h is out of range: a speed is more than 0 and at most 40 km/h");
  EXPECT_EQ(errorOf("走って、時速50キロで走れ"),
            "s.txt:3: '走って、時速50キロで走れ': 時速50キロ is out of range: a speed is more than 0 and at most 40 km/h");
  EXPECT_EQ(errorOf("turn right 1000 degrees"), "s.txt:3: 'turn right 1000 degrees': 1000 degrees is out of range: an angle is 0 to 999 degrees");
  EXPECT_EQ(errorOf("右に22.5度曲がれ"), "s.txt:3: '右に22.5度曲がれ': 22.5度 is not a whole number of degrees (an angle is 0 to 999 degrees)");
  EXPECT_EQ(errorOf("十二メートル跳べ"), "s.txt:3: '十二メートル跳べ': 十二メートル is out of range: a jump is more than 0 and at most 10 m");
  EXPECT_EQ(errorOf("speed up by 50 km/h"),
            "s.txt:3: 'speed up by 50 km/h': 50 km/h is out of range: a speed change is more than 0 and at most 40 km/h");
}

TEST(NaturalLanguage, NotUnderstoodIsReportedWithSuggestions) {
  // English is answered in English; Japanese in Japanese and the paper's forms.
  EXPECT_EQ(errorOf("fly"), "s.txt:3: unknown command 'fly' (did you mean run, jog or stop?)");
  EXPECT_EQ(errorOf("飛行"), "s.txt:3: unknown command '飛行' (did you mean 走れ, 停止 or 右折?)");
  // A phrase that completes the input comes first.
  EXPECT_EQ(errorOf("turn"), "s.txt:3: unknown command 'turn' (did you mean turn right, turn left or turn right 45 degrees?)");
  // A part not understood is not dropped, even when the rest is impossible.
  EXPECT_EQ(errorOf("run 1000 km/h, fly"), "s.txt:3: unknown command 'run 1000 km/h, fly' (did you mean run at 15 km/h, jump 150 cm or run?)");
}

TEST(NaturalLanguage, ThePapersStrictnessHoldsInsideALine) {
  EXPECT_EQ(errorOf("走って、1000右折"),
            "s.txt:3: '1000右折': the angle before 右折 must be three digits, 000 to 999 (did you mean 100右折, 000右折 or 100左折?)");
}

TEST(NaturalLanguage, CommandValues) {
  const auto c = parseCommandText("時速12.5キロで走って、右に45度曲がって、少し遅く、二・五メートル跳べ");
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c[0], (Command{CommandKind::kSetSpeed, 0, 0, 12.5}));
  EXPECT_EQ(c[1], (Command{CommandKind::kRun}));
  EXPECT_EQ(c[2], (Command{CommandKind::kTurn, -45.0}));
  EXPECT_EQ(c[3], (Command{CommandKind::kSpeed, 0, -0.5}));
  EXPECT_EQ(c[4], (Command{CommandKind::kJump, 0, 0, 0, 2.5}));
}

TEST(NaturalLanguage, EveryExampleIsRead) {
  EXPECT_GE(naturalLanguageExamples().size(), 20u);
  EXPECT_LE(naturalLanguageExamples().size(), 50u);
  for (const auto& example : naturalLanguageExamples()) EXPECT_NO_THROW(parseCommandText(toUtf8(example))) << toUtf8(example);
}

}  // namespace
}  // namespace hashire::motion

namespace hashire::motion {
namespace {

// What `plan` shows as canonical text must be typeable: it parses back to the same commands.
TEST(NaturalLanguage, CanonicalTextParsesBackToTheSameCommands) {
  for (const auto& phrase : kPhrases) {
    const auto commands = parseCommandText(phrase.input);
    EXPECT_EQ(parseCommandText(canonicalText(commands)), commands) << phrase.input << " → " << canonicalText(commands);
  }
}

}  // namespace
}  // namespace hashire::motion
