#pragma once
// Fortran list-directed input as ATB reads a `.lin` deck (the ATB V.3 input deck format
// section 0): each READ begins on a new line, takes as many values as it needs, separated by
// blanks or commas, goes on to the following lines if a line has too few, and drops the rest of
// its last line (where the decks keep their "Card X.y" tags). Strings are quoted ('...' or
// "...", a doubled quote stands for itself), r*v repeats a value, blank lines are skipped.
//
// Stricter than Fortran, so that a wrong count is an error and not a silent shift of every later
// card: a value on its wrong type is an error (an integer field takes no decimal point), and so
// is a number or string left on the last line of a READ (a tag is text that is neither). Null
// values (",,", "r*") and the "/" terminator are not supported: the decks use none.

#include <string>
#include <vector>

#include "deck/card_source.h"
#include "model/vector3.h"

namespace atb::deck {

class ListDirectedReader;

// One list-directed READ of one card. Errors name the deck file, the line of the value, the
// card label and the field.
class CardRead {
public:
    int readInt(const std::string& field);
    double readReal(const std::string& field);
    std::string readString(const std::string& field);
    // Three reals, fields "NAME(1)".."NAME(3)".
    Vector3 readVector3(const std::string& field);

    // Ends the READ: the rest of its last line is dropped, and it must not hold another value.
    // Returns where the card was.
    CardSource finish();

    const CardSource& getSource() const { return m_source; }

private:
    friend class ListDirectedReader;
    CardRead(ListDirectedReader& reader, CardSource source, int line);

    struct Token {
        std::string text;
        bool quoted = false;
        int line = 0;
    };
    Token readToken(const std::string& field);
    bool scanToValue(const std::string& field);  // false at the end of the deck
    Token scanToken(const std::string& field);
    Token expandRepeat(const Token& token, const std::string& field);
    void checkNothingLeft();
    [[noreturn]] void fail(const Token& token, const std::string& field, const std::string& why);

    ListDirectedReader& m_reader;
    CardSource m_source;
    int m_line;  // 0-based index of the current line
    std::size_t m_column = 0;
    bool m_afterValue = false;  // a comma now is the separator after a value
    int m_repeatsLeft = 0;      // r*v: further copies of m_repeated still to deliver
    Token m_repeated;
};

class ListDirectedReader {
public:
    ListDirectedReader(const std::string& text, std::string file);
    // Throws InputError if the file cannot be read.
    static ListDirectedReader openFile(const std::string& path);

    // Before a card group (A.1, B.1, each E.1, ...): skips lines whose first item begins with
    // '#', as ATB's CHECK_COMMENT does, and blank lines.
    void skipComments();

    // Starts the READ of `card` on the next line. `subject` says what the card describes.
    CardRead beginCard(const std::string& card, const std::string& subject = "");

    // True if a line with something other than blanks is left.
    bool hasMoreData() const;
    int getNextLineNumber() const { return m_next + 1; }
    const std::string& getFile() const { return m_file; }

private:
    friend class CardRead;
    std::vector<std::string> m_lines;
    std::string m_file;
    int m_next = 0;  // 0-based index of the next line a READ starts on
};

}  // namespace atb::deck
