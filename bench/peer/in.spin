# From the settled restart: the plate at 1000 rpm from angle 0 for tspin seconds, then a restart.
# vars: plate  tag  tspin  skin  cmodel erest
variable  period equal 60.0/1000.0
read_restart    restart/${tag}_settled.restart
communicate     single vel yes
newton          off
include         in.contact
include         in.walls
fix             integr all nve/sphere
fix             rot all move/mesh mesh plate rotate origin 0.0 0.0 0.0 axis 0.0 0.0 1.0 period ${period}
compute         cn   all contact/atom
compute         cnm  all reduce ave c_cn
thermo_style    custom step time atoms ke c_cnm cpu
thermo          1000
thermo_modify   lost ignore norm no
variable        nspin equal round(${tspin}/dt)
run             ${nspin}
write_restart   restart/${tag}_spun.restart
