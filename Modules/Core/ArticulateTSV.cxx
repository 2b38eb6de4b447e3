#include "ArticulateTSV.h"

#include <sstream>

namespace articulate
{
int TSVTable::Column(const std::string& name) const
{
  for (std::size_t c = 0; c < this->Header.size(); ++c)
  {
    if (this->Header[c] == name)
    {
      return static_cast<int>(c);
    }
  }
  return -1;
}

const std::string& TSVTable::Get(std::size_t r, const std::string& column) const
{
  const int c = this->Column(column);
  if (c < 0)
  {
    throw std::out_of_range("no column '" + column + "'");
  }
  return this->Rows.at(r).at(static_cast<std::size_t>(c));
}

TSVTable ParseTSV(const std::string& text, const std::string& source)
{
  TSVTable table;
  std::istringstream in(text);
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    std::vector<std::string> cells;
    std::size_t begin = 0;
    for (;;)
    {
      const std::size_t tab = line.find('\t', begin);
      cells.push_back(line.substr(begin, tab == std::string::npos ? std::string::npos : tab - begin));
      if (tab == std::string::npos)
      {
        break;
      }
      begin = tab + 1;
    }
    if (table.Header.empty())
    {
      table.Header = cells;
      continue;
    }
    if (cells.size() + 1 == table.Header.size())
    {
      cells.emplace_back();
    }
    if (cells.size() != table.Header.size())
    {
      std::ostringstream msg;
      msg << source << ":" << lineNumber << ": " << cells.size() << " cells where the header has "
          << table.Header.size();
      throw std::runtime_error(msg.str());
    }
    table.Rows.push_back(cells);
    table.Lines.push_back(lineNumber);
  }
  if (table.Header.empty())
  {
    throw std::runtime_error(source + ":" + std::to_string(lineNumber) + ": no header row");
  }
  return table;
}
} // namespace articulate
