// Reports from metrics JSON: one number format, tables with the paper beside ours, the checks.
#include <gtest/gtest.h>

#include "omni3d/reports/format.h"
#include "omni3d/reports/paper_values.h"
#include "omni3d/reports/report.h"

namespace omni3d::reports {
namespace {
using nlohmann::json;

TEST(Format, NumbersPrintAsThePaperPrintsThem) {
  EXPECT_EQ(format_number(0.24), "0.24");
  EXPECT_EQ(format_number(99.948), "99.948");
  EXPECT_EQ(format_number(594.60), "594.6");
  EXPECT_EQ(format_number(15.529), "15.529");
  EXPECT_EQ(format_number(1.23456789e-7), "1.2346e-07");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_cell(json(7)), "7");
  EXPECT_EQ(format_cell(json(nullptr)), "\u2013");
  EXPECT_EQ(format_cell(json(true)), "yes");
  EXPECT_EQ(format_cell(json("text")), "text");
}

TEST(PaperValues, Section5) {
  EXPECT_EQ(paper::kTable1MeanErrorPx, 0.24);
  EXPECT_EQ(paper::kTable2StdErrorPx, 0.26);
  EXPECT_EQ(paper::kTable3TranslationMm[2], 99.948);
  EXPECT_EQ(paper::kTable4EstimatedMm[5], 594.60);
  EXPECT_EQ(paper::kTable5MeanErrorMm[1], 15.529);
  EXPECT_EQ(paper::kTable5StdErrorMm[4], 7.485);
  EXPECT_EQ(paper::kSlamMeanErrorPct, 12.0);
}

json example_metrics(bool with_checks) {
  json m = {
      {"scenario", "table1"},
      {"description", "Calibration <synthetic>"},
      {"file", "scenarios/paper/table1.yaml"},
      {"seed", 3},
      {"stage_order", {"calib", "a_first"}},
      {"stages",
       {{"calib",
         {{"type", "calibrate"},
          {"metrics", {{"mean_px", 0.2345678}, {"nested", {{"n", 150}}}}},
          {"tables",
           {{{"title", "Table 1"},
             {"columns", {"", "paper", "omni3d"}},
             {"rows",
              {{"Mean error (px)", paper::kTable1MeanErrorPx, 0.2345678}, {"a|b", nullptr, 1}}},
             {"note", "150 points"}}}},
          {"files", {"calib.yaml"}}}},
        {"a_first", {{"type", "echo"}, {"metrics", json::object()}}}}}};
  if (with_checks) {
    m["checks"] = {{{"metric", "calib.mean_px"},
                    {"max", 0.3},
                    {"value", 0.2345678},
                    {"passed", true},
                    {"why", "as good as the paper"}},
                   {{"metric", "calib.std_px"},
                    {"max", 0.2},
                    {"passed", false},
                    {"why", ""},
                    {"message", "missing"}}};
  }
  return m;
}

TEST(Markdown, TablesMetricsAndStageOrder) {
  const std::string md = markdown_report(example_metrics(false));
  EXPECT_NE(md.find("# Scenario table1\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| Mean error (px) | 0.24 | 0.23457 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a\\|b | \u2013 | 1 |"), std::string::npos) << md;  // escaped pipe
  EXPECT_NE(md.find("| calib.nested.n | 150 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Files: calib/calib.yaml."), std::string::npos) << md;
  EXPECT_LT(md.find("Stage calib"), md.find("Stage a_first"));  // scenario order, not sorted
  EXPECT_EQ(md.find("Checks"), std::string::npos);              // no checks ran
}

TEST(Markdown, ChecksSectionWhenChecksRan) {
  const std::string md = markdown_report(example_metrics(true));
  EXPECT_NE(md.find("1 of 2 checks passed"), std::string::npos) << md;
  EXPECT_NE(md.find("| calib.mean_px | <= 0.3 | 0.23457 | pass | as good as the paper |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| calib.std_px | <= 0.2 | missing | FAIL |"), std::string::npos) << md;
}

TEST(Markdown, PrintShowsTablesOnly) {
  const std::string md = markdown_tables(example_metrics(true));
  EXPECT_NE(md.find("**Table 1**"), std::string::npos);
  EXPECT_EQ(md.find("calib.nested.n"), std::string::npos);
  EXPECT_NE(md.find("checks passed"), std::string::npos);
}

// Issue 22: report.md gives the description, keys and cells as text, as report.html does: no raw
// HTML, entity, link or emphasis gets through, and plain keys such as mean_px stay as they are.
TEST(Markdown, EscapesHtmlAndMarkdown) {
  json m = example_metrics(false);
  m["description"] = "# <img src=x onerror=alert(1)> &amp; [a](javascript:x)\n- *b* `c` _d_";
  m["stages"]["calib"]["metrics"]["<script>"] = 1;
  m["stages"]["calib"]["tables"][0]["note"] = "<b>bold</b>";
  const std::string md = markdown_report(m);
  // Each of these only ever after a backslash.
  for (const std::string raw : {"<img", "<script", "<b>", "&amp;", "[a]", "*b*", "`c`", "_d_"}) {
    for (size_t at = md.find(raw); at != std::string::npos; at = md.find(raw, at + 1)) {
      EXPECT_TRUE(at > 0 && md[at - 1] == '\\') << raw << " in\n" << md;
    }
  }
  EXPECT_EQ(md.find("\n- "), std::string::npos) << md;
  EXPECT_NE(md.find("\\# \\<img src=x onerror=alert(1)> \\&amp; \\[a\\](javascript:x) - \\*b\\* "
                    "\\`c\\` \\_d\\_\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| calib.\\<script> | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("\\<b>bold\\</b>"), std::string::npos) << md;
  EXPECT_NE(md.find("| calib.mean_px | 0.23457 |"), std::string::npos) << md;
}

TEST(Html, EscapesAndSaysTheSame) {
  const std::string html = html_report(example_metrics(true));
  EXPECT_NE(html.find("Calibration &lt;synthetic&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<synthetic>"), std::string::npos);
  EXPECT_NE(html.find("<td>0.23457</td>"), std::string::npos);
  EXPECT_NE(html.find("<caption>Table 1</caption>"), std::string::npos);
  EXPECT_NE(html.find("1 of 2 checks passed"), std::string::npos);
}

TEST(Combined, ScenariosInOrder) {
  json second = example_metrics(false);
  second["scenario"] = "table2";
  const std::string md = markdown_combined({example_metrics(false), second}, "Paper");
  EXPECT_EQ(md.rfind("# Paper\n", 0), 0u);
  EXPECT_NE(md.find("2 scenarios: table1, table2."), std::string::npos);
  EXPECT_LT(md.find("## Scenario table1"), md.find("## Scenario table2"));
  EXPECT_NE(html_combined({second}, "Paper").find("<h2>Scenario table2</h2>"), std::string::npos);
}

// The front page of a run of several scenarios: a contents table linking each scenario's report
// with its checks, then every table (the paper's value beside ours) and every check.
TEST(Index, EveryTableEveryCheckAndALinkToEachReport) {
  json second = example_metrics(true);
  second["scenario"] = "table<2>";
  second["stages"]["calib"]["tables"][0]["title"] = "Table 2";
  const std::string html = html_index({example_metrics(false), second}, "The paper");
  EXPECT_NE(html.find("<h1>The paper</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("2 scenarios; 1 of 2 checks passed (1 failed)."), std::string::npos) << html;
  // The contents: one row per scenario, in the run's order, each linking its report.
  const size_t first = html.find("<td><a href=\"table1/report.html\">table1</a></td>");
  const size_t second_row =
      html.find("<td><a href=\"table&lt;2&gt;/report.html\">table&lt;2&gt;</a></td>");
  ASSERT_NE(first, std::string::npos) << html;
  ASSERT_NE(second_row, std::string::npos) << html;
  EXPECT_LT(first, second_row);
  EXPECT_NE(html.find("table1</a></td><td>not run</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("&gt;</a></td><td>1 of 2 passed, 1 FAILED</td>"), std::string::npos) << html;
  // Each scenario's tables with the paper's figure beside ours, and its checks.
  EXPECT_NE(html.find("<caption>Table 1</caption>"), std::string::npos) << html;
  EXPECT_NE(html.find("<caption>Table 2</caption>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>Mean error (px)</td><td>0.24</td><td>0.23457</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>calib.std_px</td><td>&lt;= 0.2</td><td>missing</td><td>FAIL</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<h2><a href=\"table1/report.html\">Scenario table1</a></h2>"),
            std::string::npos)
      << html;
  // Tables only: the metric listings and the figures stay in the scenarios' reports.
  EXPECT_EQ(html.find("calib.nested.n"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(Index, SaysWhenNoCheckRan) {
  const std::string html = html_index({example_metrics(false)}, "Paper");
  EXPECT_NE(html.find("1 scenario; no checks were run (omni3d run --check runs them)."),
            std::string::npos)
      << html;
}

}  // namespace
}  // namespace omni3d::reports
