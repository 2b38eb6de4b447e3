// The thesis corpus (Appendix 16.1): 50 short, 11 long A, 55 long B sentences;
// and the five of the lip-reading test (13.3) apart from it.
#include "ArticulateTestCheck.h"
#include "vtkCorpusSentences.h"
#include "vtkTable.h"
#include "vtkSmartPointer.h"

int TestCorpusSentences(int, char*[])
{
  int failures = 0;
  using S = vtkCorpusSentences;
  ARTICULATE_CHECK(failures, S::GetNumberOfSentences("short") == 50 && S::GetNumberOfSentences("long-a") == 11 &&
      S::GetNumberOfSentences("long-b") == 55 && S::GetNumberOfSentences("all") == 116, "");
  ARTICULATE_CHECK(failures, S::GetSentence("long-a", 0) == "The birch canoe slid on the smooth planks.", "");
  ARTICULATE_CHECK(failures, S::GetSentence("long-a", 10) == "Hoist the load to your left shoulder.", "");
  ARTICULATE_CHECK(failures, S::GetSentence("short", 0) == "I'm not happy with them." &&
      S::GetSentence("short", 49) == "We had a good meeting.", S::GetSentence("short", 49));
  ARTICULATE_CHECK(failures, S::GetSentence("long-b", 54) == "I think she was a trustworthy person.", "");
  ARTICULATE_CHECK(failures, S::GetSentenceId("long-b", 6) == "long-b-07" && S::GetSentenceId("short", 0) == "short-01", "");
  ARTICULATE_CHECK(failures, S::GetNumberOfSentences("medium") == 0 && !S::IsSet("medium") &&
      S::GetSentence("short", 50).empty(), "");
  // The lip-reading test's five sentences (thesis 13.3), not in the corpus.
  ARTICULATE_CHECK(failures, S::IsSet("perception") && S::GetNumberOfSentences("perception") == 5 &&
      S::GetSentence("perception", 0) == "No time for coffee breaks" &&
      S::GetSentence("perception", 4) == "There is no Santa Claus." && S::GetSentenceId("perception", 1) == "perception-02",
    S::GetSentence("perception", 0));
  vtkSmartPointer<vtkTable> all;
  all.TakeReference(S::NewSentenceTable("all"));
  ARTICULATE_CHECK(failures, all->GetNumberOfRows() == 116, all->GetNumberOfRows());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
