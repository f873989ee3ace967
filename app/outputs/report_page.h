// report.html's fixed parts, kept apart from the code that writes the page: the page's style sheet (also index.html's)
// and its script (RUN, the run's data, is defined before it). Raw strings, so the CSS and JS read as they are and the
// page's bytes are exactly these; no build step, and the compiler tracks the dependency like any header.
#pragma once

namespace imubench {
namespace report_page {

// The Content-Security-Policy of a page without script (index.html, grade's): nothing runs, nothing is fetched.
inline constexpr const char* kNoScriptCsp =
    "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; img-src "
    "'self' data:; base-uri 'none'; form-action 'none'\">\n";

inline constexpr const char* kStyle = R"CSS(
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
#pil{display:flex;gap:18px;flex-wrap:wrap}#pil>div:first-child{flex:1 1 520px;min-width:0}
#serial{height:260px;overflow:auto;white-space:pre;font:12px/1.35 monospace;background:#111;color:#ddd}
#lcd{font:18px/1.3 monospace;padding:8px 12px;white-space:pre;border-radius:4px;min-width:17ch}
)CSS";

// The page's script: RUN (the data) is defined before it.
inline constexpr const char* kScript = R"JS(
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
function placeCursors(){for(var k=0;k<N;k++)placeCursor(k);showPil(cursorT);}
// The serial monitor and the LCD at time t (the whole output when no time is set): the lines printed by then.
var serialEl=document.getElementById('serial'),lcdEl=document.getElementById('lcd'),shownSerial=-1;
function upTo(a,t){var lo=0,hi=a.length;while(lo<hi){var m=(lo+hi)>>1;if(a[m][0]<=t)lo=m+1;else hi=m;}return lo;}
function showPil(t){if(RUN.serial&&serialEl){var n=t===null?RUN.serial.length:upTo(RUN.serial,t);
    if(n!==shownSerial){shownSerial=n;var from=Math.max(0,n-400),s='';for(var i=from;i<n;i++)s+=RUN.serial[i][1]+'\n';
      if(t===null&&RUN.serialMore)s+='… '+RUN.serialMore+' more lines in serial.txt\n';
      serialEl.textContent=s;serialEl.scrollTop=serialEl.scrollHeight;}}
  if(RUN.lcd&&lcdEl){var k=t===null?RUN.lcd.length:upTo(RUN.lcd,t);var l=k>0?RUN.lcd[k-1]:null;
    lcdEl.textContent=l?(l[1]+'\n'+l[2]):'\n';lcdEl.style.background=l?'rgb('+l[3]+','+l[4]+','+l[5]+')':'#222';
    lcdEl.style.color=l&&(l[3]+l[4]+l[5])>380?'#111':'#eee';}}
showPil(null);
// Every plot shows the same time window: a zoom or pan of one moves the others.
function sync(src){if(syncing)return;syncing=true;win=src.xAxisRange();
for(var k=0;k<N;k++){var g=graphs[k];if(!g||g===src)continue;var o=g.xAxisRange();if(o[0]!==win[0]||o[1]!==win[1])g.updateOptions({dateWindow:win});}
syncing=false;placeCursors();}
// The axes' numbers and the legend's with the page's decimal sign (a comma in French, as the report's tables), rounded
// to the 4 decimals of digitsAfterDecimal.
function num(v){var s=String(Math.round(v*1e4)/1e4);return RUN.comma?s.replace('.',','):s;}
function numberAxes(){var f={axisLabelFormatter:num,valueFormatter:num};
  return {x:f,y:{axisLabelWidth:60,axisLabelFormatter:num,valueFormatter:num}};}
// A plot is made when it comes into view (the first ones at once): the page is usable before the last is drawn.
function build(k){if(graphs[k])return;var ch=RUN.charts[k];
  var box=document.getElementById('c'+k),leg=document.getElementById('l'+k);
  var series={},colors=[],labels=['t'],vis=[];
  ch.series.forEach(function(s){labels.push(s.label);colors.push(s.colour);vis.push(s.est<0||estOn[s.est]);
    series[s.label]={strokePattern:s.dash.length?s.dash:null,strokeWidth:s.width};});
  syncing=true;
  var g=new Dygraph(box,rows(ch),{labels:labels,colors:colors,series:series,visibility:vis,connectSeparatedPoints:true,
    logscale:!!ch.log,title:ch.title,ylabel:ch.ylabel,xlabel:RUN.xlabel,legend:'always',labelsDiv:leg,labelsSeparateLines:true,
    dateWindow:win,digitsAfterDecimal:4,animatedZooms:false,axes:numberAxes(),
    underlayCallback:function(ctx,area,gr){(ch.shade||[]).forEach(function(s){var a=gr.toDomXCoord(s[0]),b=gr.toDomXCoord(s[1]);
      ctx.fillStyle='#e4e4e4';ctx.fillRect(a,area.y,Math.max(b-a,1),area.h);});},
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
if(RUN.serial){var T2=RUN.serial.length?RUN.serial[Math.floor(RUN.serial.length/2)][0]:0;cursorT=T2;placeCursors();
  var lines=serialEl.textContent.split('\n').filter(function(x){return x.length;}).length,want=Math.min(400,upTo(RUN.serial,T2));
  check(lines===want||want===0,'the serial monitor at '+T2+' s shows the '+want+' last lines printed by then ('+lines+')');
  cursorT=null;placeCursors();}
if(RUN.est.length>0){var before=ink(graphs[0]).hash;setEstimator(0,false);var hidden=ink(graphs[0]).hash;setEstimator(0,true);
  var again=ink(graphs[0]).hash;check(before!==hidden,'hiding '+RUN.est[0].name+' changes plot 0');check(again===before,'showing it again restores plot 0');}
else check(!!RUN.serial,'no estimator to toggle');
out.push('first_draw_ms '+Math.round(firstMs)+' (from navigation start; the first plot in '+Math.round(firstMs-t0)+' ms of script, all '+N+' plots '+Math.round(allMs+firstMs-t0)+' ms)');
function finish(){check(errors.length===0,'no script error'+(errors.length?': '+errors.join(' | '):''));
  var el=document.getElementById('selftest');el.textContent='SELFTEST '+(bad?'FAIL':'PASS')+'\n'+out.join('\n');document.title='SELFTEST '+(bad?'FAIL':'PASS');}
// Zooming one plot moves every other plot to the same window.
if(N>1){var w0=[RUN.duration*0.25,RUN.duration*0.5];graphs[0].updateOptions({dateWindow:w0});
  var moved=graphs.filter(function(g){var r=g.xAxisRange();return Math.abs(r[0]-w0[0])<1e-9&&Math.abs(r[1]-w0[1])<1e-9;}).length;
  check(moved===N,'zooming plot 0 to ['+w0[0]+', '+w0[1]+'] s: '+moved+' of '+N+' plots show that window');
  graphs[0].updateOptions({dateWindow:[0,RUN.duration]});}
// How many plots have their cursor at t (within a pixel).
function cursorsAt(t){return graphs.filter(function(g,k){var c=cursors[k];
  return c.style.display==='block'&&Math.abs(parseFloat(c.style.left)-g.toDomXCoord(t))<=1;}).length;}
// The page's side of the video link, checked without waiting on the decoder (headless Chromium's virtual time runs
// ahead of it under load): currentTime holds a new position as soon as it is set, and the page answers the video's
// 'seeked' event. The video at T puts every plot's cursor at T; a click on a plot at T' seeks the video to the plotted
// sample nearest T' and puts every cursor there.
function videoChecks(){var T=RUN.duration/2;video.currentTime=T;video.dispatchEvent(new Event('seeked'));
  var n=cursorsAt(T);check(n===N,'the video sought to '+T+' s: '+n+' of '+N+' plot cursors there');
  var k=N>1?1:0,g=graphs[k],T1=RUN.duration/4,el=g.mouseEventElement_;
  var ts=RUN.t.filter(function(t,i){return RUN.charts[k].series.some(function(s){return s.v[i]!==null;});});  // its points
  var near=ts.reduce(function(b,t){return Math.abs(t-T1)<Math.abs(b-T1)?t:b;},ts[0]);
  el.scrollIntoView();var r=el.getBoundingClientRect(),a=g.getArea(),x=r.left+g.toDomXCoord(T1),y=r.top+a.y+a.h/2;
  var ev=function(type,target){target.dispatchEvent(new MouseEvent(type,{bubbles:true,cancelable:true,clientX:x,clientY:y,view:window}));};
  ev('mousemove',el);ev('mousedown',el);ev('mouseup',document);
  check(Math.abs(video.currentTime-near)<1e-3,'a click on plot '+k+' at '+T1+' s seeks the video to '+video.currentTime+
    ' s (the nearest plotted sample: '+near+' s)');
  n=cursorsAt(video.currentTime);check(n===N,'... and puts '+n+' of '+N+' plot cursors there');finish();}
if(!RUN.video){out.push('no video in this run');finish();return;}
var done=false;function vcheck(){if(done)return;done=true;
  check(isFinite(video.duration)&&Math.abs(video.duration-RUN.duration)<=1/RUN.fps+0.001,'video duration '+video.duration+' s, the run '+RUN.duration+' s');videoChecks();}
if(video.readyState>=1)vcheck();else{video.addEventListener('loadedmetadata',vcheck);video.addEventListener('error',function(){if(done)return;check(false,'video error '+(video.error&&video.error.code));done=true;finish();});
  setTimeout(function(){if(!done){check(false,'video metadata not loaded in 8 s');done=true;finish();}},8000);}
})();
)JS";

}  // namespace report_page
}  // namespace imubench
