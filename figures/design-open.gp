# caption: Left: Newton history of the zero-pressure open-configuration solve with the exponential law (case design-open). Right: misfit of the automatic tuning's iterates (loaded free edge and height against their targets), coarse to fine, for the standard valve and the +2 mm height valve (case design-tuning).
set terminal pdfcairo size 6.5in,2.8in font ',9'
set output out.'/design-open.pdf'
set multiplot layout 1,2
set logscale y
set format y '10^{%T}'
set xlabel 'Newton iteration'
set ylabel '|F|_2 (dyn)'
f = results.'/design-open.dat'
# the data blocks (two blank lines apart) that hold data: gnuplot's STATS_blocks also counts the
# empty one after the file's last separator
blocks(file) = int(system("awk 'BEGIN { b = 0; blank = 2 } /^[ \\t]*$/ { blank++; next } /^#/ { next } { if (blank >= 2) b++; blank = 0 } END { print b }' '".file."'"))
plot for [i=0:blocks(f)-1] f index i u 2:3 w lp pt 7 ps 0.5 t sprintf('N = %d', 96*2**i)
set xlabel 'tuning iterate (all levels in sequence)'
set ylabel 'misfit (cm)'
g = results.'/design-tuning.dat'
plot for [i=0:blocks(g)-1] g index i u 0:8 w lp pt 7 ps 0.5 t word('standard plus2mm_height standard_published_N384', i + 1) noenhanced  # case names, literal
unset multiplot
