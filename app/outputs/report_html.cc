#include "app/outputs/report_html.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/outputs/plots.h"
#include "app/util/lang.h"

namespace imubench {

std::string dygraphsDir() {
  const char* d = std::getenv("IMUBENCH_DYGRAPHS_DIR");
  return d && *d ? d : "/usr/share/javascript/dygraphs";
}

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&')
      o += "&amp;";
    else if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

// A string as a JavaScript literal safe inside <script> (no "</" that could close it).
std::string jsString(const std::string& s) {
  std::string j = nlohmann::json(s).dump();
  std::string o;
  for (size_t i = 0; i < j.size(); ++i) {
    if (j[i] == '<' && i + 1 < j.size() && j[i + 1] == '/') {
      o += "<\\/";
      ++i;
    } else {
      o += j[i];
    }
  }
  return o;
}

// Inline Markdown: `code`, **bold**, [text](href); ![images](...) dropped.
std::string inlineMd(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size();) {
    if (s[i] == '`') {
      const size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        o += "<code>" + escape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      const size_t e = s.find("**", i + 2);
      if (e != std::string::npos) {
        o += "<strong>" + inlineMd(s.substr(i + 2, e - i - 2)) + "</strong>";
        i = e + 2;
        continue;
      }
    }
    const bool image = s[i] == '!' && i + 1 < s.size() && s[i + 1] == '[';
    if (s[i] == '[' || image) {
      const size_t b = s.find("](", i);
      const size_t e = b == std::string::npos ? b : s.find(')', b);
      if (e != std::string::npos) {
        if (!image)
          o += "<a href=\"" + escape(s.substr(b + 2, e - b - 2)) + "\">" + inlineMd(s.substr(i + 1, b - i - 1)) + "</a>";
        i = e + 1;
        continue;
      }
    }
    o += escape(std::string(1, s[i]));
    ++i;
  }
  return o;
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> c;
  std::string t = line;
  while (!t.empty() && (t.back() == ' ' || t.back() == '\r')) t.pop_back();
  if (!t.empty() && t.front() == '|') t.erase(0, 1);
  if (!t.empty() && t.back() == '|') t.pop_back();
  std::string cur;
  for (char ch : t) {
    if (ch == '|') {
      c.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  c.push_back(cur);
  for (auto& x : c) {
    const size_t a = x.find_first_not_of(' '), b = x.find_last_not_of(' ');
    x = a == std::string::npos ? "" : x.substr(a, b - a + 1);
  }
  return c;
}

const char* kStyle = R"CSS(
body{font:15px/1.45 "DejaVu Sans",Arial,sans-serif;margin:0 auto;max-width:1500px;padding:0 18px 40px;color:#222}
h1{font-size:1.6em;margin:.6em 0 .2em}h2{font-size:1.25em;border-bottom:1px solid #ccc;margin-top:1.6em}
table{border-collapse:collapse;margin:.6em 0;font-size:.92em}th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}
th:first-child,td:first-child{text-align:left}tr:nth-child(even){background:#f5f5f5}
pre{background:#f6f6f6;padding:8px 10px;overflow:auto;font-size:.88em}code{background:#f0f0f0;padding:0 3px}
#top{display:flex;gap:18px;align-items:flex-start;flex-wrap:wrap}#top video{max-width:640px;width:100%;background:#000}
#toggles{columns:2;font-size:.92em;min-width:260px}#toggles label{display:block;white-space:nowrap}
.sw{display:inline-block;width:22px;height:0;border-top:3px solid;vertical-align:middle;margin:0 5px}
.chart{display:flex;gap:8px;margin:6px 0 16px}.plot{position:relative;flex:1 1 auto;height:260px;min-width:0}
.legend{width:230px;flex:none;font-size:.8em}.legend .dygraph-legend-line{border-bottom-width:3px}
.cursor{position:absolute;top:0;bottom:22px;width:0;border-left:1.5px solid #c00;pointer-events:none;display:none}
.help{color:#555;font-size:.9em}#selftest{white-space:pre;font:12px monospace}
)CSS";

// The page's script: RUN (the data) is defined before it.
const char* kScript = R"JS(
(function(){
var errors=[];
window.addEventListener('error',function(e){errors.push(String(e.message||e));});
var origError=console.error;console.error=function(){errors.push(Array.prototype.join.call(arguments,' '));origError.apply(console,arguments);};
var t0=performance.now(),firstDraw=null;
var video=document.getElementById('video');
var N=RUN.charts.length,graphs=new Array(N),cursors=new Array(N),syncing=false,cursorT=null,win=[0,RUN.duration];
var estOn=RUN.est.map(function(){return true;});
function rows(ch){var n=RUN.t.length,out=new Array(n);for(var i=0;i<n;i++){var r=[RUN.t[i]];for(var j=0;j<ch.series.length;j++)r.push(ch.series[j].v[i]);out[i]=r;}return out;}
function placeCursor(k){var g=graphs[k],c=cursors[k];if(!g)return;if(cursorT===null){c.style.display='none';return;}
var a=g.getArea(),x=g.toDomXCoord(cursorT);if(x<a.x||x>a.x+a.w){c.style.display='none';return;}c.style.left=x+'px';c.style.display='block';}
function placeCursors(){for(var k=0;k<N;k++)placeCursor(k);}
// Every plot shows the same time window: a zoom or pan of one moves the others.
function sync(src){if(syncing)return;syncing=true;win=src.xAxisRange();
for(var k=0;k<N;k++){var g=graphs[k];if(!g||g===src)continue;var o=g.xAxisRange();if(o[0]!==win[0]||o[1]!==win[1])g.updateOptions({dateWindow:win});}
syncing=false;placeCursors();}
// A plot is made when it comes into view (the first ones at once): the page is usable before the last is drawn.
function build(k){if(graphs[k])return;var ch=RUN.charts[k];
  var box=document.getElementById('c'+k),leg=document.getElementById('l'+k);
  var series={},colors=[],labels=['t'],vis=[];
  ch.series.forEach(function(s){labels.push(s.label);colors.push(s.colour);vis.push(s.est<0||estOn[s.est]);
    series[s.label]={strokePattern:s.dash.length?s.dash:null,strokeWidth:s.width};});
  syncing=true;
  var g=new Dygraph(box,rows(ch),{labels:labels,colors:colors,series:series,visibility:vis,connectSeparatedPoints:true,
    logscale:!!ch.log,title:ch.title,ylabel:ch.ylabel,xlabel:RUN.xlabel,legend:'always',labelsDiv:leg,labelsSeparateLines:true,
    dateWindow:win,digitsAfterDecimal:4,animatedZooms:false,axes:{y:{axisLabelWidth:60}},
    clickCallback:function(e,x){cursorT=x;if(video){video.currentTime=Math.max(0,Math.min(x,video.duration||x));}placeCursors();},
    drawCallback:function(gr,initial){if(!initial)sync(gr);}});
  syncing=false;
  graphs[k]=g;var c=document.createElement('div');c.className='cursor';box.appendChild(c);cursors[k]=c;placeCursor(k);
  if(firstDraw===null)firstDraw=performance.now();}
function buildAll(){for(var k=0;k<N;k++)build(k);}
for(var k=0;k<Math.min(3,N);k++)build(k);
if('IntersectionObserver' in window){var io=new IntersectionObserver(function(es){es.forEach(function(e){
  if(e.isIntersecting){build(+e.target.id.slice(1));io.unobserve(e.target);}});},{rootMargin:'400px'});
  for(var k=3;k<N;k++)io.observe(document.getElementById('c'+k));}
else buildAll();
// One checkbox per estimator: its curves in every plot.
function setEstimator(k,on){estOn[k]=on;RUN.charts.forEach(function(ch,c){if(!graphs[c])return;
  ch.series.forEach(function(s,j){if(s.est===k)graphs[c].setVisibility(j,on);});});}
RUN.est.forEach(function(e,k){var cb=document.getElementById('e'+k);cb.addEventListener('change',function(){setEstimator(k,cb.checked);});});
if(video){
  var follow=function(){cursorT=video.currentTime;placeCursors();if(!video.paused&&!video.ended)requestAnimationFrame(follow);};
  video.addEventListener('play',function(){requestAnimationFrame(follow);});
  video.addEventListener('timeupdate',follow);video.addEventListener('seeked',follow);
}
window.imubench={graphs:graphs,setEstimator:setEstimator,errors:errors,buildAll:buildAll};
if(location.hash!=='#selftest')return;
// The self-test (headless Chromium): its verdict in #selftest.
var firstMs=firstDraw,t1=performance.now();buildAll();var allMs=performance.now()-t1;
function ink(g){var cv=g.hidden_||g.graphDiv.querySelector('canvas');var w=cv.width,h=cv.height;
  var c2=document.createElement('canvas');c2.width=w;c2.height=h;var x=c2.getContext('2d',{willReadFrequently:true});x.drawImage(cv,0,0);
  var d=x.getImageData(0,0,w,h).data,n=0,hash=0;
  for(var i=0;i<d.length;i+=4){if(d[i+3]>0&&(d[i]<250||d[i+1]<250||d[i+2]<250))n++;hash=(hash*31+d[i]+7*d[i+1]+13*d[i+2]+d[i+3])|0;}
  return {w:w,h:h,n:n,hash:hash};}
var out=[],bad=0;function check(ok,msg){out.push((ok?'ok   ':'FAIL ')+msg);if(!ok)bad++;}
var dpr=window.devicePixelRatio||1;
graphs.forEach(function(g,k){var p=ink(g),box=document.getElementById('c'+k);
  var ew=Math.round(box.clientWidth*dpr),eh=Math.round(box.clientHeight*dpr);
  check(p.w===ew&&p.h===eh&&p.w>100&&p.h>100,'plot '+k+' ('+RUN.charts[k].title+'): canvas '+p.w+'x'+p.h+', box '+ew+'x'+eh);
  check(p.n>0.01*p.w*p.h,'plot '+k+': '+p.n+' inked pixels of '+(p.w*p.h));});
check(graphs.length===N&&N>=9,N+' plots');
if(RUN.est.length>0){var before=ink(graphs[0]).hash;setEstimator(0,false);var hidden=ink(graphs[0]).hash;setEstimator(0,true);
  var again=ink(graphs[0]).hash;check(before!==hidden,'hiding '+RUN.est[0].name+' changes plot 0');check(again===before,'showing it again restores plot 0');}
else check(false,'no estimator to toggle');
out.push('first_draw_ms '+Math.round(firstMs)+' (from navigation start; the first plot in '+Math.round(firstMs-t0)+' ms of script, all '+N+' plots '+Math.round(allMs+firstMs-t0)+' ms)');
function finish(){check(errors.length===0,'no script error'+(errors.length?': '+errors.join(' | '):''));
  var el=document.getElementById('selftest');el.textContent='SELFTEST '+(bad?'FAIL':'PASS')+'\n'+out.join('\n');document.title='SELFTEST '+(bad?'FAIL':'PASS');}
if(!RUN.video){out.push('no video in this run');finish();return;}
var done=false;function vcheck(){if(done)return;done=true;
  check(isFinite(video.duration)&&Math.abs(video.duration-RUN.duration)<=1/RUN.fps+0.001,'video duration '+video.duration+' s, the run '+RUN.duration+' s');finish();}
if(video.readyState>=1)vcheck();else{video.addEventListener('loadedmetadata',vcheck);video.addEventListener('error',function(){if(done)return;check(false,'video error '+(video.error&&video.error.code));done=true;finish();});
  setTimeout(function(){if(!done){check(false,'video metadata not loaded in 8 s');done=true;finish();}},8000);}
})();
)JS";

void num(std::ostringstream& o, float a) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.5g", static_cast<double>(a));
  o << b;
}

// One series on the shared grid (two points a column): null where empty, NaN where broken.
std::string values(const DecimatedSeries& s) {
  std::ostringstream o;
  o << "[";
  for (int c = 0; c < s.columns(); ++c) {
    float a, b;
    if (c) o << ",";
    if (!s.points(c, a, b)) {
      o << "null,null";
    } else if (std::isnan(a)) {
      o << "NaN,NaN";
    } else {
      num(o, a);
      o << ",";
      num(o, b);
    }
  }
  o << "]";
  return o.str();
}

struct JsSeries {
  std::string label, colour;
  std::string dash;  // JS array
  double width;
  int est;  // index in RUN.est, -1 for the truth and sensors
  const DecimatedSeries* s;
};

}  // namespace

std::string markdownToHtml(const std::string& md) {
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ostringstream o;
  std::string para;
  auto flush = [&] {
    if (!para.empty()) o << "<p>" << inlineMd(para) << "</p>\n";
    para.clear();
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) {
      flush();
      o << "<pre>";
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) o << escape(lines[i]) << "\n";
      o << "</pre>\n";
    } else if (l.rfind("#", 0) == 0) {
      flush();
      size_t n = l.find_first_not_of('#');
      const int level = static_cast<int>(std::min<size_t>(n, 4));
      o << "<h" << level << ">" << inlineMd(l.substr(std::min(l.size(), n + 1))) << "</h" << level << ">\n";
    } else if (l.rfind("|", 0) == 0) {
      flush();
      o << "<table>\n";
      bool head = i + 1 < lines.size() && lines[i + 1].rfind("|-", 0) == 0;
      for (; i < lines.size() && lines[i].rfind("|", 0) == 0; ++i) {
        if (lines[i].rfind("|-", 0) == 0) continue;
        o << "<tr>";
        for (const auto& c : cells(lines[i])) o << (head ? "<th>" : "<td>") << inlineMd(c) << (head ? "</th>" : "</td>");
        o << "</tr>\n";
        head = false;
      }
      --i;
      o << "</table>\n";
    } else if (l.rfind("- ", 0) == 0) {
      flush();
      o << "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i) o << "<li>" << inlineMd(lines[i].substr(2)) << "</li>\n";
      --i;
      o << "</ul>\n";
    } else if (l.find_first_not_of(" \t\r") == std::string::npos) {
      flush();
    } else if (l.rfind("![", 0) == 0) {
      flush();  // the PNGs: the page draws its own plots
    } else {
      para += (para.empty() ? "" : " ") + l;
    }
  }
  flush();
  return o.str();
}

bool reportHtml(const Scenario& s, const PlotSeries& ps, const ReportHtmlInputs& in, std::string& html,
                std::string& error) {
  const std::string dir = dygraphsDir();
  std::ifstream js(dir + "/dygraph.min.js"), css(dir + "/dygraph.min.css");
  if (!js || !css) {
    error = "report.html not written: " + dir + "/dygraph.min.js not found (install libjs-dygraphs)";
    return false;
  }
  std::stringstream jsb, cssb;
  jsb << js.rdbuf();
  cssb << css.rdbuf();
  std::string lib = jsb.str(), libcss = cssb.str();
  for (std::string* t : {&lib, &libcss}) {  // no source-map fetch from a file:// page
    const size_t p = t->find("\n//# sourceMappingURL=");
    if (p != std::string::npos) t->erase(p);
    const size_t q = t->find("/*# sourceMappingURL=");
    if (q != std::string::npos) t->erase(q);
  }
  if (lib.find("</script") != std::string::npos) {
    error = "report.html not written: " + dir + "/dygraph.min.js holds '</script'";
    return false;
  }
  const Lang L = s.lang;
  // The estimators, and the charts.
  std::vector<const PlotSeries::Estimator*> est;
  if (ps.estimate_rows >= 1)
    for (const auto& e : ps.estimators) est.push_back(&e);
  const char* kDash[] = {"[]", "[10,5]", "[10,4,3,4]", "[4,4]", "[10,3,3,3,3,3]"};
  int family_pos[3] = {0, 0, 0};
  std::vector<std::string> est_dash;
  for (const auto* e : est) est_dash.push_back(kDash[family_pos[estimatorFamily(e->name)]++ % 5]);
  struct Chart {
    std::string title, ylabel;
    bool log = false;
    std::vector<JsSeries> series;
  };
  std::vector<Chart> charts;
  const std::string truth = tr(L, "truth", "vérité");
  const char* angle_name[3] = {tr(L, "roll", "ROULIS"), tr(L, "pitch", "TANGAGE"), tr(L, "yaw", "LACET")};
  for (int a = 0; a < 3; ++a) {
    Chart c{angle_name[a], std::string(angle_name[a]) + (a == 2 ? tr(L, ", unwrapped [°]", ", déroulé [°]") : " [°]"), false, {}};
    for (size_t k = 0; k < est.size(); ++k)
      if (a != 2 || est[k]->has_heading)
        c.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k),
                            &est[k]->angle[static_cast<size_t>(a)].series()});
    c.series.push_back({truth, "#000000", "[6,4]", 2.2, -1, &ps.truth_angle[static_cast<size_t>(a)].series()});
    charts.push_back(c);
  }
  if (!est.empty()) {
    Chart tilt{tr(L, "tilt error", "erreur d'inclinaison"), tr(L, "tilt error [°]", "erreur d'inclinaison [°]"), true, {}};
    Chart head{tr(L, "heading error (estimators with a heading)", "erreur de cap (estimateurs qui ont un cap)"),
               tr(L, "heading error [°]", "erreur de cap [°]"), false, {}};
    for (size_t k = 0; k < est.size(); ++k) {
      tilt.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k), &est[k]->tilt_err});
      if (est[k]->has_heading)
        head.series.push_back({est[k]->name, estimatorColour(est[k]->name), est_dash[k], 1.4, static_cast<int>(k),
                               &est[k]->heading_err.series()});
    }
    charts.push_back(tilt);
    if (!head.series.empty()) charts.push_back(head);
  }
  const char* axis_colour[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  if (ps.imu_rows >= 1) {
    Chart rate{tr(L, "gyroscope as converted by the driver (uncalibrated), and the true rate",
                  "gyromètre converti par le driver (non étalonné), et la vitesse vraie"),
               tr(L, "rate [°/s]", "vitesse [°/s]"), false, {}};
    for (int k = 0; k < 3; ++k) rate.series.push_back({std::string("g") + "xyz"[k], axis_colour[k], "[]", 1.2, -1, &ps.conv[static_cast<size_t>(k)]});
    for (int k = 0; k < 3; ++k)
      rate.series.push_back({truth + " " + "xyz"[k], axis_colour[k], "[6,4]", 2.0, -1, &ps.truth_rate[static_cast<size_t>(k)]});
    charts.push_back(rate);
    Chart acc{tr(L, "accelerometer as converted by the driver", "accéléromètre converti par le driver"),
              tr(L, "specific force [g]", "force spécifique [g]"), false, {}};
    for (int k = 0; k < 3; ++k) acc.series.push_back({std::string("a") + "xyz"[k], axis_colour[k], "[]", 1.2, -1, &ps.conv[static_cast<size_t>(3 + k)]});
    charts.push_back(acc);
    for (int sensor = 0; sensor < 2; ++sensor) {
      Chart raw{sensor ? tr(L, "accelerometer: raw registers (int16)", "accéléromètre : registres bruts (int16)")
                       : tr(L, "gyroscope: raw registers (int16)", "gyromètre : registres bruts (int16)"),
                "LSB", false, {}};
      for (int k = 0; k < 3; ++k)
        raw.series.push_back({std::string("raw ") + (sensor ? "a" : "g") + "xyz"[k], axis_colour[k], "[]", 1.2, -1,
                              &ps.raw[static_cast<size_t>(3 * sensor + k)]});
      charts.push_back(raw);
    }
  }
  for (int k = 0; k < 4; ++k) {
    Chart q{std::string(tr(L, "quaternion ", "quaternion ")) + "q_" + "wxyz"[k], std::string("q_") + "wxyz"[k], false, {}};
    for (size_t e = 0; e < est.size(); ++e)
      q.series.push_back({est[e]->name, estimatorColour(est[e]->name), est_dash[e], 1.4, static_cast<int>(e),
                          &est[e]->q[static_cast<size_t>(k)]});
    q.series.push_back({truth, "#000000", "[6,4]", 2.2, -1, &ps.truth_q[static_cast<size_t>(k)]});
    charts.push_back(q);
  }
  // RUN: the data.
  std::ostringstream d;
  d << "var RUN={duration:" << s.duration_s << ",fps:" << s.video.fps << ",video:" << (in.has_video ? "true" : "false")
    << ",xlabel:" << jsString(tr(L, "time [s]", "temps [s]")) << ",t:[";
  const DecimatedSeries& grid = ps.truth_angle[0].series();
  for (int c = 0; c < grid.columns(); ++c) {
    char b[48];
    std::snprintf(b, sizeof(b), "%s%.7g,%.7g", c ? "," : "", grid.columnTime(c, 0), grid.columnTime(c, 1));
    d << b;
  }
  d << "],est:[";
  for (size_t k = 0; k < est.size(); ++k)
    d << (k ? "," : "") << "{name:" << jsString(est[k]->name) << ",heading:" << (est[k]->has_heading ? "true" : "false") << "}";
  d << "],charts:[";
  for (size_t c = 0; c < charts.size(); ++c) {
    d << (c ? ",\n" : "\n") << "{title:" << jsString(charts[c].title) << ",ylabel:" << jsString(charts[c].ylabel)
      << ",log:" << (charts[c].log ? "true" : "false") << ",series:[";
    for (size_t j = 0; j < charts[c].series.size(); ++j) {
      const JsSeries& sr = charts[c].series[j];
      d << (j ? ",\n" : "\n") << "{label:" << jsString(sr.label) << ",colour:'" << sr.colour << "',dash:" << sr.dash
        << ",width:" << sr.width << ",est:" << sr.est << ",v:" << values(*sr.s) << "}";
    }
    d << "]}";
  }
  d << "]};\n";
  // The page.
  std::string head_md = in.report_md, rest_md;
  const size_t sec = in.report_md.find("\n## ");
  if (sec != std::string::npos) {
    head_md = in.report_md.substr(0, sec + 1);
    rest_md = in.report_md.substr(sec + 1);
  }
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(L) << "\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(s.name)
    << " — imubench</title>\n<style>" << libcss << "</style>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  h << markdownToHtml(head_md);
  h << "<div id=\"top\">\n";
  if (in.has_video)
    h << "<video id=\"video\" src=\"video.mp4\" controls preload=\"metadata\" muted></video>\n";
  h << "<div><h2 style=\"margin-top:0\">" << tr(L, "Estimators shown", "Estimateurs affichés") << "</h2><div id=\"toggles\">\n";
  for (size_t k = 0; k < est.size(); ++k)
    h << "<label><input type=\"checkbox\" id=\"e" << k << "\" checked><span class=\"sw\" style=\"border-color:"
      << estimatorColour(est[k]->name) << "\"></span>" << escape(est[k]->name) << "</label>\n";
  if (est.empty()) h << "<p>" << tr(L, "No estimate in this run.", "Aucune estimation dans cette exécution.") << "</p>\n";
  h << "</div><p class=\"help\">"
    << tr(L, "Drag to zoom (every plot follows), shift-drag to pan, double-click to reset. The values under the cursor "
             "are listed beside each plot. Click a plot to move the video there; the red line follows the video.",
          "Glisser pour zoomer (toutes les courbes suivent), Maj+glisser pour déplacer, double-clic pour revenir. Les "
          "valeurs sous le curseur s'affichent à côté de chaque courbe. Un clic sur une courbe y place la vidéo ; la "
          "ligne rouge suit la vidéo.")
    << "</p></div>\n</div>\n<h2>" << tr(L, "Plots", "Courbes") << "</h2>\n";
  for (size_t c = 0; c < charts.size(); ++c)
    h << "<div class=\"chart\"><div class=\"plot\" id=\"c" << c << "\"></div><div class=\"legend\" id=\"l" << c
      << "\"></div></div>\n";
  h << markdownToHtml(rest_md);
  for (const auto& md : in.extra_sections_md) h << markdownToHtml(md);
  h << "<h2>" << tr(L, "Scenario (as resolved)", "Scénario (tel que résolu)") << "</h2>\n<details><summary>scenario.yaml</summary><pre>"
    << escape(in.scenario_yaml) << "</pre></details>\n<pre id=\"selftest\"></pre>\n";
  h << "<script>" << lib << "</script>\n<script>\n" << d.str() << "</script>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
  html = h.str();
  return true;
}

std::string indexHtml(Lang lang, const std::string& title, const std::string& intro_md, const std::string& table_md,
                      const std::vector<std::pair<std::string, std::string>>& links) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"" << langName(lang) << "\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
    << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>" << escape(title) << "</h1>\n"
    << markdownToHtml(intro_md) << markdownToHtml(table_md);
  if (!links.empty()) {
    h << "<h2>" << tr(lang, "Runs", "Exécutions") << "</h2>\n<ul>\n";
    for (const auto& l : links) h << "<li><a href=\"" << escape(l.second) << "\">" << escape(l.first) << "</a></li>\n";
    h << "</ul>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace imubench
