<?xml version="1.0" encoding="utf-8"?>
<!-- sdfgrid-medium: the bumpy torus of volumes/torus.vol as a glass boundary (eta 1.5)
     full of a bluish scattering medium, under a spot light and a constant environment:
     paths refract into it, scatter inside and leave through the surface they meet from
     inside. -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="32"/>

    <integrator type="volpath">
        <integer name="max_depth" value="24"/>
    </integrator>

    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world">
            <lookat origin="0, 1.6, 3.2" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/>
            <integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <emitter type="constant">
        <rgb name="radiance" value="0.6, 0.6, 0.6"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="1.5, 3, 1" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <rgb name="intensity" value="15, 15, 15"/>
        <float name="cutoff_angle" value="25"/>
    </emitter>
    <shape type="rectangle" id="floor">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>
    <shape type="sdfgrid" id="jelly">
        <string name="filename" value="volumes/torus.vol"/>
        <transform name="to_world">
            <scale x="2.2" y="1.8" z="2.2"/><translate value="-1.1, -0.6, -1.1"/>
        </transform>
        <bsdf type="dielectric">
            <float name="int_ior" value="1.5"/>
        </bsdf>
        <medium type="homogeneous" name="interior">
            <rgb name="albedo" value="0.6, 0.8, 0.95"/>
            <float name="sigma_t" value="4"/>
            <phase type="hg"><float name="g" value="0.3"/></phase>
        </medium>
    </shape>
</scene>
